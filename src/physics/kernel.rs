//! The per-step arithmetic over all modes, on arrays of real and imaginary parts so that the loops
//! over n vectorize. One step of mode n (see [`super::propagator`]):
//!
//! ```text
//! z+  = T00 z + T01 z' + H0 Q + R0 dQ
//! z'+ = T10 z + T11 z' + H1 Q + R1 dQ,   Q = e^{i n theta0} kappa_n (F_t + i n f)
//! ```
//!
//! with theta0 = phi0 - Theta(t+h) and kappa_n = 1/(pi r) (1/(2 pi r) for n = 0); dQ is the change
//! of Q over the step (first-order hold). The hub-acceleration load on n = 1 is added by the caller.

use num_complex::Complex64;

type C = Complex64;

/// Complex values as separate real and imaginary arrays.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Split {
    pub re: Vec<f64>,
    pub im: Vec<f64>,
}

impl Split {
    pub fn zeros(len: usize) -> Self {
        Self { re: vec![0.0; len], im: vec![0.0; len] }
    }

    pub fn get(&self, n: usize) -> C {
        C::new(self.re[n], self.im[n])
    }

    pub fn set(&mut self, n: usize, value: C) {
        self.re[n] = value.re;
        self.im[n] = value.im;
    }

    pub fn fill_zero(&mut self) {
        self.re.fill(0.0);
        self.im.fill(0.0);
    }
}

/// The cached discrete propagator of every mode for one (h, Omega).
#[derive(Clone, Debug, Default)]
pub(crate) struct StepTable {
    pub t00: Split,
    pub t01: Split,
    pub t10: Split,
    pub t11: Split,
    pub h0: Split,
    pub h1: Split,
    pub r0: Split,
    pub r1: Split,
}

impl StepTable {
    pub fn zeros(len: usize) -> Self {
        let z = || Split::zeros(len);
        Self { t00: z(), t01: z(), t10: z(), t11: z(), h0: z(), h1: z(), r0: z(), r1: z() }
    }

    pub fn set(&mut self, n: usize, step: &super::propagator::ModeStep) {
        self.t00.set(n, step.transition[(0, 0)]);
        self.t01.set(n, step.transition[(0, 1)]);
        self.t10.set(n, step.transition[(1, 0)]);
        self.t11.set(n, step.transition[(1, 1)]);
        self.h0.set(n, step.hold[0]);
        self.h1.set(n, step.hold[1]);
        self.r0.set(n, step.ramp[0]);
        self.r1.set(n, step.ramp[1]);
    }
}

/// `phase[n] = e^{i n theta}` for n = 0..len, in eight interleaved recurrences so that the
/// multiplications do not form one long dependency chain (rounding grows like n/8 ulp).
pub(crate) fn fill_phases(theta: f64, phase: &mut Split) {
    let len = phase.re.len();
    let base = C::from_polar(1.0, theta);
    let mut p = C::new(1.0, 0.0);
    for n in 0..len.min(8) {
        phase.set(n, p);
        p *= base;
    }
    // p = e^{i 8 theta}
    let (sr, si) = (p.re, p.im);
    for n in 8..len {
        let (pr, pi) = (phase.re[n - 8], phase.im[n - 8]);
        phase.re[n] = pr * sr - pi * si;
        phase.im[n] = pr * si + pi * sr;
    }
}

/// Load per unit of F_t and of f for each mode: Q = phase (kappa F_t + i kappa n f).
#[derive(Clone, Debug, Default)]
pub(crate) struct LoadGains {
    pub tangential: Vec<f64>,
    pub radial: Vec<f64>,
}

/// The contact loads held over a step (and their change over it).
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct ContactLoads {
    pub tangential: f64,
    pub radial: f64,
    pub tangential_change: f64,
    pub radial_change: f64,
}

/// One step of every mode from (z, z') into (z_next, z'_next). Returns false if any new value
/// is not finite (the caller then keeps the old state).
#[allow(clippy::too_many_arguments)]
pub(crate) fn advance(
    z: &Split,
    z_dot: &Split,
    z_next: &mut Split,
    z_dot_next: &mut Split,
    table: &StepTable,
    phase: &Split,
    gains: &LoadGains,
    loads: &ContactLoads,
) -> bool {
    let len = z.re.len();
    let (zr, zi, vr, vi) = (&z.re[..len], &z.im[..len], &z_dot.re[..len], &z_dot.im[..len]);
    let (pr, pi) = (&phase.re[..len], &phase.im[..len]);
    let (gt, gf) = (&gains.tangential[..len], &gains.radial[..len]);
    let t = table;
    let (a_re, a_im, b_re, b_im) = (&t.t00.re[..len], &t.t00.im[..len], &t.t01.re[..len], &t.t01.im[..len]);
    let (c_re, c_im, d_re, d_im) = (&t.t10.re[..len], &t.t10.im[..len], &t.t11.re[..len], &t.t11.im[..len]);
    let (h0r, h0i, h1r, h1i) = (&t.h0.re[..len], &t.h0.im[..len], &t.h1.re[..len], &t.h1.im[..len]);
    let (r0r, r0i, r1r, r1i) = (&t.r0.re[..len], &t.r0.im[..len], &t.r1.re[..len], &t.r1.im[..len]);
    let (out_zr, out_zi) = (&mut z_next.re[..len], &mut z_next.im[..len]);
    let (out_vr, out_vi) = (&mut z_dot_next.re[..len], &mut z_dot_next.im[..len]);
    let ramp = loads.tangential_change != 0.0 || loads.radial_change != 0.0;
    for n in 0..len {
        // Q = phase * (gt F_t + i gf f)
        let (qr, qi) = (gt[n] * loads.tangential, gf[n] * loads.radial);
        let (lr, li) = (pr[n] * qr - pi[n] * qi, pr[n] * qi + pi[n] * qr);
        let mut new_zr =
            a_re[n] * zr[n] - a_im[n] * zi[n] + b_re[n] * vr[n] - b_im[n] * vi[n] + h0r[n] * lr - h0i[n] * li;
        let mut new_zi =
            a_re[n] * zi[n] + a_im[n] * zr[n] + b_re[n] * vi[n] + b_im[n] * vr[n] + h0r[n] * li + h0i[n] * lr;
        let mut new_vr =
            c_re[n] * zr[n] - c_im[n] * zi[n] + d_re[n] * vr[n] - d_im[n] * vi[n] + h1r[n] * lr - h1i[n] * li;
        let mut new_vi =
            c_re[n] * zi[n] + c_im[n] * zr[n] + d_re[n] * vi[n] + d_im[n] * vr[n] + h1r[n] * li + h1i[n] * lr;
        if ramp {
            let (dqr, dqi) = (gt[n] * loads.tangential_change, gf[n] * loads.radial_change);
            let (dr, di) = (pr[n] * dqr - pi[n] * dqi, pr[n] * dqi + pi[n] * dqr);
            new_zr += r0r[n] * dr - r0i[n] * di;
            new_zi += r0r[n] * di + r0i[n] * dr;
            new_vr += r1r[n] * dr - r1i[n] * di;
            new_vi += r1r[n] * di + r1i[n] * dr;
        }
        out_zr[n] = new_zr;
        out_zi[n] = new_zi;
        out_vr[n] = new_vr;
        out_vi[n] = new_vi;
    }
    all_finite(out_zr) && all_finite(out_zi) && all_finite(out_vr) && all_finite(out_vi)
}

/// True if no value is NaN or infinite (x * 0 is NaN exactly for those), with four independent
/// accumulators so that the loop vectorizes.
fn all_finite(values: &[f64]) -> bool {
    let mut acc = [0.0f64; 4];
    let chunks = values.chunks_exact(4);
    let rest = chunks.remainder();
    for c in chunks {
        for k in 0..4 {
            acc[k] += c[k] * 0.0;
        }
    }
    let tail: f64 = rest.iter().map(|x| x * 0.0).sum();
    (acc[0] + acc[1] + acc[2] + acc[3] + tail) == 0.0
}

/// Contact-point sums: w = -sum n Im(z e^{-i n theta0}), v = sum Re(z e^{-i n theta0}),
/// dw = -sum n Im((d0 z + d1 z' + i n Omega z) e^{-i n theta0}), with `phase` = e^{i n theta0}.
#[allow(clippy::too_many_arguments)]
pub(crate) fn contact_sums(
    z: &Split,
    z_dot: &Split,
    phase: &Split,
    rate_z: &Split,
    rate_z_dot: &Split,
    omega: f64,
) -> (f64, f64, f64) {
    let len = z.re.len();
    let (zr, zi, vr, vi) = (&z.re[..len], &z.im[..len], &z_dot.re[..len], &z_dot.im[..len]);
    let (pr, pi) = (&phase.re[..len], &phase.im[..len]);
    let (ar, ai, br, bi) = (&rate_z.re[..len], &rate_z.im[..len], &rate_z_dot.re[..len], &rate_z_dot.im[..len]);
    let (mut w, mut v, mut dw) = (0.0, 0.0, 0.0);
    for n in 0..len {
        let nf = n as f64;
        // z e^{-i n theta0} = z conj(phase)
        let re = zr[n] * pr[n] + zi[n] * pi[n];
        let im = zi[n] * pr[n] - zr[n] * pi[n];
        v += re;
        w -= nf * im;
        // dz/dt + i n Omega z
        let rr = ar[n] * zr[n] - ai[n] * zi[n] + br[n] * vr[n] - bi[n] * vi[n] - nf * omega * zi[n];
        let ri = ar[n] * zi[n] + ai[n] * zr[n] + br[n] * vi[n] + bi[n] * vr[n] + nf * omega * zr[n];
        dw -= nf * (ri * pr[n] - rr * pi[n]);
    }
    (w, v, dw)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn phases_match_direct_evaluation() {
        // 500 modes: the interleaved recurrence stays within ~70 ulp of e^{i n theta}.
        let mut phase = Split::zeros(501);
        fill_phases(0.7, &mut phase);
        for n in 0..=500 {
            let exact = C::from_polar(1.0, 0.7 * n as f64);
            assert!((phase.get(n) - exact).norm() < 1e-13, "n = {n}");
        }
    }

    #[test]
    fn finiteness_check_sees_every_position() {
        for len in [1, 3, 4, 7, 31] {
            for bad in 0..len {
                for value in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                    let mut v = vec![1.0; len];
                    v[bad] = value;
                    assert!(!all_finite(&v));
                }
            }
            assert!(all_finite(&vec![1e300; len]));
        }
    }
}
