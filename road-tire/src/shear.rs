//! The tread in shear (docs/road.md, "Tread shear"): a bristle per contact point along the
//! road's tangent, its deflection carried by the material, capped by static and kinetic Coulomb
//! friction, and solved implicitly with the ring's tangential compliance over each substep.
//!
//! With the normal forces solved, the slip displacement of the substep at the points in contact
//! is affine in the shear forces f (`sigma = sigma_0 + G f`, G the ring's compliance at the points
//! along the road's tangent), and a sticking point's force is
//! `f_i = ds_i k_x xi*_i - kappa_i sigma_i` (`kappa_i = ds_i (k_x + c_x / h)`, xi* the transported
//! deflection). A sliding point carries `mu_slide u_i` with the sign of its sticking force. An
//! active-set iteration finds the sliding points; nothing is explicit in k_x.

/// What the shear carries from one substep to the next, per contact point.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ShearState {
    /// The bristle's deflection xi along the road's tangent (tip relative to base) [m].
    pub deflection: Vec<f64>,
    /// Whether the point slid in the last substep (its friction limit is then `mu_slide`).
    pub sliding: Vec<bool>,
    /// The shear force's load on the ring in the last substep, radial (toward the hub) and
    /// tangential [N]: the next normal solve takes them in its free response.
    pub radial_load: Vec<f64>,
    pub tangential_load: Vec<f64>,
}

impl ShearState {
    pub fn with_points(k: usize) -> Self {
        Self {
            deflection: vec![0.0; k],
            sliding: vec![false; k],
            radial_load: vec![0.0; k],
            tangential_load: vec![0.0; k],
        }
    }

    /// Whether the state fits `k` points and is finite.
    pub fn fits(&self, k: usize) -> bool {
        [self.deflection.len(), self.sliding.len(), self.radial_load.len(), self.tangential_load.len()]
            .iter()
            .all(|&n| n == k)
            && self.deflection.iter().chain(&self.radial_load).chain(&self.tangential_load).all(|x| x.is_finite())
    }

    /// Back to undeflected bristles without load.
    pub fn clear(&mut self) {
        self.deflection.fill(0.0);
        self.sliding.fill(false);
        self.radial_load.fill(0.0);
        self.tangential_load.fill(0.0);
    }
}

/// Reused storage of [`solve_shear`].
#[derive(Clone, Debug, Default)]
pub struct ShearWorkspace {
    sticking: Vec<bool>,
    next: Vec<bool>,
    index: Vec<usize>,
    matrix: Vec<f64>,
    rhs: Vec<f64>,
}

/// One point of the shear problem (a point in contact).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ShearPoint {
    /// The sticking force with no shear anywhere: `ds k_x xi* - kappa sigma_0` [N].
    pub free_force: f64,
    /// `ds (k_x + c_x / h)` [N/m].
    pub kappa: f64,
    /// The friction limit of a sticking point [N]: `mu u`, or `mu_slide u` after sliding.
    pub limit: f64,
    /// The sliding force's magnitude, `mu_slide u` [N].
    pub slide: f64,
    /// Whether the point stuck at the end of the last substep (the first guess).
    pub stuck: bool,
}

/// What [`solve_shear`] did.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ShearReport {
    pub iterations: usize,
    pub converged: bool,
}

/// Solves the shear forces `f` of the `points` (s of them) with the compliance `g` (s x s,
/// row-major: the slip displacement at i per unit shear force at j); `sticking[i]` tells the
/// result. Sticking points solve `f_i + kappa_i sum_j g_ij f_j = free_force_i` with the sliding
/// forces known; a point slides where its sticking force exceeds its limit, with the sign of it.
pub fn solve_shear(
    points: &[ShearPoint],
    g: &[f64],
    work: &mut ShearWorkspace,
    f: &mut [f64],
    sticking: &mut [bool],
) -> ShearReport {
    let s = points.len();
    work.sticking.clear();
    work.sticking.extend(points.iter().map(|p| p.stuck));
    work.next.clear();
    work.next.resize(s, false);
    // The first sliding forces take the sign of the free force.
    for (fi, p) in f.iter_mut().zip(points) {
        *fi = if p.stuck { 0.0 } else { p.slide * p.free_force.signum() };
    }
    let max_iterations = 2 * s + 4;
    let mut report = ShearReport { iterations: 0, converged: false };
    for iteration in 0..max_iterations {
        report.iterations = iteration + 1;
        solve_sticking(points, g, work, f);
        // Each point's sticking force with the others as they are.
        let mut changed = false;
        for i in 0..s {
            let p = &points[i];
            let row = &g[i * s..(i + 1) * s];
            let others: f64 =
                row.iter().zip(f.iter()).enumerate().filter(|&(j, _)| j != i).map(|(_, (g, f))| g * f).sum();
            let trial = (p.free_force - p.kappa * others) / (1.0 + p.kappa * row[i]);
            let stick = trial.abs() <= p.limit;
            work.next[i] = stick;
            if !stick {
                let sliding = p.slide * trial.signum();
                changed |= sliding.to_bits() != f[i].to_bits();
                f[i] = sliding;
            }
            changed |= stick != work.sticking[i];
        }
        std::mem::swap(&mut work.sticking, &mut work.next);
        if !changed {
            report.converged = true;
            break;
        }
    }
    if !report.converged {
        // The last iterate with every force within its limit.
        solve_sticking(points, g, work, f);
        for (fi, p) in f.iter_mut().zip(points) {
            *fi = fi.clamp(-p.limit.max(p.slide), p.limit.max(p.slide));
        }
    }
    sticking.copy_from_slice(&work.sticking);
    report
}

/// The forces of the sticking points of `work.sticking`, the sliding ones in `f` held (Gaussian
/// elimination with partial pivoting; the matrix I + kappa G is diagonally dominant for the
/// ring's compliance, and tends to kappa G, a compliance, as k_x grows).
fn solve_sticking(points: &[ShearPoint], g: &[f64], work: &mut ShearWorkspace, f: &mut [f64]) {
    let s = points.len();
    work.index.clear();
    work.index.extend((0..s).filter(|&i| work.sticking[i]));
    let n = work.index.len();
    if n == 0 {
        return;
    }
    work.matrix.clear();
    work.matrix.resize(n * n, 0.0);
    work.rhs.clear();
    for (r, &i) in work.index.iter().enumerate() {
        let p = &points[i];
        let row = &g[i * s..(i + 1) * s];
        let sliding: f64 = (0..s).filter(|&j| !work.sticking[j]).map(|j| row[j] * f[j]).sum();
        work.rhs.push(p.free_force - p.kappa * sliding);
        for (c, &j) in work.index.iter().enumerate() {
            work.matrix[r * n + c] = p.kappa * row[j] + if r == c { 1.0 } else { 0.0 };
        }
    }
    let (a, x) = (&mut work.matrix, &mut work.rhs);
    for col in 0..n {
        let pivot = (col..n).max_by(|&p, &q| a[p * n + col].abs().total_cmp(&a[q * n + col].abs())).unwrap_or(col);
        if pivot != col {
            for c in 0..n {
                a.swap(col * n + c, pivot * n + c);
            }
            x.swap(col, pivot);
        }
        let diagonal = a[col * n + col];
        if diagonal == 0.0 {
            continue;
        }
        for r in col + 1..n {
            let factor = a[r * n + col] / diagonal;
            if factor != 0.0 {
                for c in col..n {
                    a[r * n + c] -= factor * a[col * n + c];
                }
                x[r] -= factor * x[col];
            }
        }
    }
    for r in (0..n).rev() {
        let sum: f64 = (r + 1..n).map(|c| a[r * n + c] * x[c]).sum();
        let diagonal = a[r * n + r];
        x[r] = if diagonal == 0.0 { 0.0 } else { (x[r] - sum) / diagonal };
    }
    for (&i, &xi) in work.index.iter().zip(x.iter()) {
        f[i] = xi;
    }
}

/// The deflection of `values` (one per point, evenly spaced from `first` by `spacing`)
/// interpolated linearly at `angle`; 0 beyond the points (material that enters undeflected).
pub fn interpolate(values: &[f64], first: f64, spacing: f64, angle: f64) -> f64 {
    let position = (angle - first) / spacing;
    let last = values.len() - 1;
    if !(position >= 0.0 && position <= last as f64) {
        return 0.0;
    }
    let lo = (position.floor() as usize).min(last);
    if lo == last {
        return values[last];
    }
    let fraction = position - lo as f64;
    values[lo] + fraction * (values[lo + 1] - values[lo])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn independent_points_stick_within_their_limit_and_slide_beyond_it() {
        // No coupling: a sticking point's force is its free force; a point beyond its limit
        // slides at mu_slide u with the free force's sign.
        let p = |free_force, stuck| ShearPoint { free_force, kappa: 1e5, limit: 100.0, slide: 80.0, stuck };
        let points = [p(50.0, true), p(-150.0, true), p(90.0, false)];
        let (mut f, mut sticking) = ([0.0; 3], [false; 3]);
        let report = solve_shear(&points, &[0.0; 9], &mut ShearWorkspace::default(), &mut f, &mut sticking);
        assert!(report.converged);
        assert_eq!(f, [50.0, -80.0, 90.0]);
        assert_eq!(sticking, [true, false, true]);
    }

    #[test]
    fn coupled_sticking_points_solve_the_implicit_system() {
        // Two sticking points: f + kappa G f = b, solved exactly (to rounding).
        let g = [2e-6, 1e-6, 1e-6, 3e-6];
        let kappa = 1e6;
        let p = |free_force| ShearPoint { free_force, kappa, limit: 1e9, slide: 1e9, stuck: true };
        let points = [p(100.0), p(50.0)];
        let (mut f, mut sticking) = ([0.0; 2], [false; 2]);
        solve_shear(&points, &g, &mut ShearWorkspace::default(), &mut f, &mut sticking);
        // (I + kappa G) = [[3, 1], [1, 4]], det 11.
        let exact = [(4.0 * 100.0 - 50.0) / 11.0, (3.0 * 50.0 - 100.0) / 11.0];
        assert!((f[0] - exact[0]).abs() < 1e-12 && (f[1] - exact[1]).abs() < 1e-12, "{f:?}");
    }

    #[test]
    fn interpolation_is_zero_beyond_the_points() {
        let v = [1.0, 3.0, 5.0];
        assert_eq!(interpolate(&v, -1.0, 1.0, -1.5), 0.0);
        assert_eq!(interpolate(&v, -1.0, 1.0, 1.5), 0.0);
        assert_eq!(interpolate(&v, -1.0, 1.0, 0.5), 4.0);
        assert_eq!(interpolate(&v, -1.0, 1.0, 1.0), 5.0);
    }
}
