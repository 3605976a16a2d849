//! The ISO 8608 class of a road profile: G_d(n0) and the waviness w fitted to its Welch PSD.
//!
//! The profile is sampled evenly over its extent: a poly line at its median point spacing (made
//! a whole fraction of the extent), an
//! OpenCRG track at its cross sections, any other shape at 1 cm. Welch's estimate (Welch 1967):
//! Hann-windowed segments of 2^m samples, the largest with at least 7 half-overlapping segments
//! (at most 2^16), each segment's least-squares line removed, the one-sided PSD
//! G(n_k) = 2 |X_k|^2 dx / sum(w_j^2) averaged over the segments.
//!
//! The band: from n_lo = max(0.011, 2 / L_seg) cycles/m (ISO 8608's lowest frequency, and two
//! frequency lines of a segment of length L_seg) to n_hi = min(10, 1 / (4 dx)) cycles/m (ISO
//! 8608's upper limit for on-road vehicles, and half the Nyquist frequency of the spacing dx).
//! The PSD is averaged in third-octave bands n0 2^(k/3) (band edges at 2^(+-1/6)) that lie in
//! the band and hold a line; the fits are least squares of log G over those bands:
//!
//! ```text
//! log G_d(n_c) = log G_d(n0) - w log(n_c / n0),   n0 = 0.1 cycles/m,
//! ```
//!
//! with w free (the waviness) and with w = 2, whose G_d(n0) gives the class (ISO 8608's classes
//! are for w = 2; Table 1: class i from A = 0 holds 8e-6 4^i <= G_d(n0) < 32e-6 4^i m^3). For
//! w = 2 the mean of n^-2 over a band is 1 / (n_a n_b) = n_c^-2 at its geometric centre n_c: the
//! band averages are unbiased. A band need not contain n0: G_d(n0) is then the fitted law's value
//! there.

use std::fmt;

use crate::fft::inverse_dft;
use crate::iso8608::{N0, RoadClass};
use crate::{Road, Shape};

/// The most samples a segment has.
const MAX_SEGMENT: usize = 1 << 16;
/// The fewest samples a segment has.
const MIN_SEGMENT: usize = 64;

/// A fitted ISO 8608 PSD.
#[derive(Clone, Debug, PartialEq)]
pub struct Classification {
    /// The class of `reference_psd`.
    pub class: RoadClass,
    /// G_d(n0) of the fit with w = 2 [m^3].
    pub reference_psd: f64,
    /// G_d(n0) and w of the fit with w free.
    pub free_reference_psd: f64,
    pub waviness: f64,
    /// The fitted band [cycles/m].
    pub band: (f64, f64),
    /// The sample spacing [m], the profile's length [m], the segment length [m] and the number
    /// of segments.
    pub spacing: f64,
    pub length: f64,
    pub segment_length: f64,
    pub segments: usize,
    /// (centre [cycles/m], mean PSD [m^3], lines) of each third-octave band.
    pub bands: Vec<(f64, f64, usize)>,
}

/// Why a profile cannot be classified.
#[derive(Clone, Debug, PartialEq)]
pub enum ClassifyError {
    NoExtent(&'static str),
    TooShort { samples: usize, needed: usize },
    NoBand { low: f64, high: f64 },
    NotFinite,
}

impl fmt::Display for ClassifyError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ClassifyError::NoExtent(kind) => write!(f, "a '{kind}' road has no profile to classify: it is level"),
            ClassifyError::TooShort { samples, needed } => {
                write!(f, "the profile has {samples} samples, fewer than the {needed} a Welch estimate needs")
            }
            ClassifyError::NoBand { low, high } => write!(
                f,
                "the profile's length and spacing support no band of ISO 8608 frequencies (from {low} to {high} \
                 cycles/m)"
            ),
            ClassifyError::NotFinite => write!(f, "the profile's heights are not finite"),
        }
    }
}

impl std::error::Error for ClassifyError {}

/// The class of `road` over its extent.
pub fn classify_road(road: &Road) -> Result<Classification, ClassifyError> {
    let (start, end) = match road.extent() {
        Some((a, b)) if a.is_finite() && b.is_finite() && b > a => (a, b),
        _ => return Err(ClassifyError::NoExtent(road.shape().name())),
    };
    let spacing = match road.shape() {
        Shape::PolyLine(p) => {
            let mut d: Vec<f64> = p.x().windows(2).map(|w| w[1] - w[0]).collect();
            d.sort_by(f64::total_cmp);
            // The extent in a whole number of intervals near the median spacing.
            (end - start) / ((end - start) / d[d.len() / 2]).round().max(1.0)
        }
        Shape::Crg(t) => (end - start) / (t.nodes().len() - 1) as f64,
        _ => 0.01,
    };
    let n = ((end - start) / spacing * (1.0 + 1e-12)).floor() as usize + 1;
    let z: Vec<f64> = (0..n).map(|j| road.height(start + j as f64 * spacing)).collect();
    classify(&z, spacing)
}

/// The class of the evenly spaced heights `z` [m], `spacing` [m] apart.
pub fn classify(z: &[f64], spacing: f64) -> Result<Classification, ClassifyError> {
    if !(z.iter().all(|v| v.is_finite()) && spacing.is_finite() && spacing > 0.0) {
        return Err(ClassifyError::NotFinite);
    }
    let needed = 4 * MIN_SEGMENT;
    if z.len() < needed {
        return Err(ClassifyError::TooShort { samples: z.len(), needed });
    }
    // The largest power of two giving >= 7 half-overlapping segments: (N - L) / (L / 2) + 1 >= 7.
    let mut seg = MIN_SEGMENT;
    while seg * 2 <= MAX_SEGMENT && z.len() >= 4 * (seg * 2) {
        seg *= 2;
    }
    let (freqs, psd, segments) = welch(z, spacing, seg);
    let segment_length = seg as f64 * spacing;
    let (low, high) = (0.011f64.max(2.0 / segment_length), 10f64.min(0.25 / spacing));
    let mut bands = Vec::new();
    for k in -30..=30 {
        let centre = N0 * 2f64.powf(k as f64 / 3.0);
        let (a, b) = (centre * 2f64.powf(-1.0 / 6.0), centre * 2f64.powf(1.0 / 6.0));
        if a < low || b > high {
            continue;
        }
        let lines: Vec<f64> = freqs.iter().zip(&psd).filter(|(f, _)| **f >= a && **f < b).map(|(_, p)| *p).collect();
        if !lines.is_empty() {
            bands.push((centre, lines.iter().sum::<f64>() / lines.len() as f64, lines.len()));
        }
    }
    if bands.len() < 2 || bands.iter().any(|b| b.1.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater)) {
        return Err(ClassifyError::NoBand { low, high });
    }
    let xs: Vec<f64> = bands.iter().map(|b| (b.0 / N0).ln()).collect();
    let ys: Vec<f64> = bands.iter().map(|b| b.1.ln()).collect();
    let m = xs.len() as f64;
    let (mx, my) = (xs.iter().sum::<f64>() / m, ys.iter().sum::<f64>() / m);
    let sxy: f64 = xs.iter().zip(&ys).map(|(x, y)| (x - mx) * (y - my)).sum();
    let sxx: f64 = xs.iter().map(|x| (x - mx) * (x - mx)).sum();
    let slope = sxy / sxx;
    let free_reference_psd = (my - slope * mx).exp();
    let reference_psd = (my + 2.0 * mx).exp();
    Ok(Classification {
        class: class_of(reference_psd),
        reference_psd,
        free_reference_psd,
        waviness: -slope,
        band: (low, high),
        spacing,
        length: (z.len() - 1) as f64 * spacing,
        segment_length,
        segments,
        bands,
    })
}

/// The ISO 8608 class whose limits hold G_d(n0) [m^3].
pub fn class_of(reference_psd: f64) -> RoadClass {
    let i = ((reference_psd / 16e-6).log(4.0) + 0.5).floor().clamp(0.0, 7.0) as usize;
    RoadClass::ALL[i]
}

/// Welch's one-sided PSD of `z` with Hann segments of `seg` samples, half overlap, each
/// segment's least-squares line removed: (frequencies, PSD, segments).
fn welch(z: &[f64], dx: f64, seg: usize) -> (Vec<f64>, Vec<f64>, usize) {
    let window: Vec<f64> =
        (0..seg).map(|j| 0.5 - 0.5 * (2.0 * std::f64::consts::PI * j as f64 / seg as f64).cos()).collect();
    let power: f64 = window.iter().map(|w| w * w).sum();
    let mut psd = vec![0.0; seg / 2 + 1];
    let mut count = 0;
    let (mut re, mut im) = (vec![0.0; seg], vec![0.0; seg]);
    let t: Vec<f64> = (0..seg).map(|j| j as f64 - 0.5 * (seg - 1) as f64).collect();
    let stt: f64 = t.iter().map(|t| t * t).sum();
    let mut start = 0;
    while start + seg <= z.len() {
        let part = &z[start..start + seg];
        let mean = part.iter().sum::<f64>() / seg as f64;
        let trend = part.iter().zip(&t).map(|(z, t)| z * t).sum::<f64>() / stt;
        for j in 0..seg {
            re[j] = (part[j] - mean - trend * t[j]) * window[j];
            im[j] = 0.0;
        }
        inverse_dft(&mut re, &mut im);
        for (k, p) in psd.iter_mut().enumerate() {
            *p += 2.0 * (re[k] * re[k] + im[k] * im[k]) * dx / power;
        }
        count += 1;
        start += seg / 2;
    }
    let freqs = (0..=seg / 2).map(|k| k as f64 / (seg as f64 * dx)).collect();
    (freqs, psd.into_iter().map(|p| p / count as f64).collect(), count)
}
