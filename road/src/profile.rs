//! The quarter car's parametric road: one feature (flat, step, cleat or sine) chosen by an integer
//! code, the FMU parameter `road.profile`, with a height, a length and a start, each an FMU
//! parameter too. The shapes are [`Step`], [`Cleat`] and [`Sine`] of [`crate::shape`]:
//!
//! x is the distance travelled by the contact point along the road [m], x = 0 at the start of the
//! run; it advances with v = omega r (positive omega = rolling forward = x increasing). Every
//! profile is zero for x at or before `start`, so a run that starts before it starts on a flat
//! road. With s = (x - start) / length:
//!
//! ```text
//! flat:   z = 0
//! step:   z = h (1 - cos(pi s)) / 2     for 0 < s < 1,  h for s >= 1   (a half-cosine ramp of length L)
//! cleat:  z = h (1 - cos(2 pi s)) / 2   for 0 < s < 1,  0 elsewhere    (a (1 - cos) bump of height h, length L)
//! sine:   z = h sin(2 pi s)             for s > 0                      (amplitude h, wavelength L)
//! ```
//!
//! The step and the cleat are C1: height and slope are continuous, the curvature jumps at the
//! ends of the ramp or bump. That is smooth enough for a convergence study with zero-order-hold
//! coupling (first order). The sine starts with a slope jump from 0 to 2 pi h / L at x = start.

use crate::shape::{Cleat, Plank, Sine, Step};
use crate::{Road, Shape};

/// Which profile, with its integer code (the FMU's `road.profile`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum ProfileKind {
    #[default]
    Flat,
    /// A smooth ramp (half cosine) from 0 to `height` over `length`.
    Step,
    /// A (1 - cos) bump of `height` and `length`.
    Cleat,
    /// A sine of amplitude `height` and wavelength `length`.
    Sine,
    /// A plank of `height` and `length` with sharp edges (the TeimOrbit `plank`, no bevel).
    Plank,
}

impl ProfileKind {
    pub const ALL: [ProfileKind; 5] =
        [ProfileKind::Flat, ProfileKind::Step, ProfileKind::Cleat, ProfileKind::Sine, ProfileKind::Plank];

    /// 0 flat, 1 step, 2 cleat, 3 sine, 4 plank.
    pub fn code(self) -> i32 {
        match self {
            ProfileKind::Flat => 0,
            ProfileKind::Step => 1,
            ProfileKind::Cleat => 2,
            ProfileKind::Sine => 3,
            ProfileKind::Plank => 4,
        }
    }

    pub fn from_code(code: i32) -> Option<Self> {
        Self::ALL.into_iter().find(|k| k.code() == code)
    }

    pub fn name(self) -> &'static str {
        match self {
            ProfileKind::Flat => "flat",
            ProfileKind::Step => "step",
            ProfileKind::Cleat => "cleat",
            ProfileKind::Sine => "sine",
            ProfileKind::Plank => "plank",
        }
    }
}

/// A road profile: kind, height h [m], length L [m] and start [m] along the road.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RoadProfile {
    pub kind: ProfileKind,
    /// Step height, cleat height or sine amplitude h [m] (negative: a dip).
    pub height: f64,
    /// Ramp length, cleat length or wavelength L [m], > 0.
    pub length: f64,
    /// Road coordinate where the feature begins [m].
    pub start: f64,
}

impl Default for RoadProfile {
    /// A flat road. The shape parameters are those of [`RoadProfile::default_cleat`], so that
    /// switching `kind` to cleat gives the bump of the convergence study.
    fn default() -> Self {
        Self { kind: ProfileKind::Flat, ..Self::default_cleat() }
    }
}

impl From<RoadProfile> for Road {
    fn from(p: RoadProfile) -> Road {
        Road::new(p.shape())
    }
}

impl RoadProfile {
    /// The bump of the convergence and stability studies (docs/cosimulation.md): 10 mm high,
    /// 0.3 m long, 1 m ahead. At the default 60 rad/s (v = 17.1 m/s) the wheel reaches it at
    /// 58 ms and crosses it in 17.5 ms, about a quarter of the wheel-hop period. With the default
    /// quarter car the contact force peaks at 1.8 times the static load and stays above 0.41 of
    /// it: the tread never leaves the road, so the run is smooth enough for a convergence study.
    pub fn default_cleat() -> Self {
        Self { kind: ProfileKind::Cleat, height: 0.01, length: 0.3, start: 1.0 }
    }

    pub fn flat() -> Self {
        Self::default()
    }

    fn step(&self) -> Step {
        Step { height: self.height, length: self.length, start: self.start }
    }

    fn cleat(&self) -> Cleat {
        Cleat { height: self.height, length: self.length, start: self.start }
    }

    fn plank(&self) -> Plank {
        Plank {
            height: self.height,
            start: self.start,
            length: self.length,
            bevel_edge_length: 0.0,
            edge_rounded: false,
        }
    }

    fn sine(&self) -> Sine {
        Sine { amplitude: self.height, wave_length: self.length, start: self.start, length: None }
    }

    /// The profile as a [`Shape`] (an endless [`Sine`] for the sine).
    pub fn shape(&self) -> Shape {
        match self.kind {
            ProfileKind::Flat => Shape::Flat,
            ProfileKind::Step => Shape::Step(self.step()),
            ProfileKind::Cleat => Shape::Cleat(self.cleat()),
            ProfileKind::Sine => Shape::Sine(self.sine()),
            ProfileKind::Plank => Shape::Plank(self.plank()),
        }
    }

    /// Height of the road above the datum at road coordinate x [m].
    pub fn height(&self, x: f64) -> f64 {
        match self.kind {
            ProfileKind::Flat => 0.0,
            ProfileKind::Step => self.step().height(x),
            ProfileKind::Cleat => self.cleat().height(x),
            ProfileKind::Sine => self.sine().height(x),
            ProfileKind::Plank => self.plank().height(x),
        }
    }

    /// dz/dx at road coordinate x [1]. At the kink of the sine (x = start) this is the slope
    /// just before it (0).
    pub fn slope(&self, x: f64) -> f64 {
        match self.kind {
            ProfileKind::Flat => 0.0,
            ProfileKind::Step => self.step().slope(x),
            ProfileKind::Cleat => self.cleat().slope(x),
            ProfileKind::Sine => self.sine().slope(x),
            ProfileKind::Plank => self.plank().slope(x),
        }
    }

    /// The road coordinates where the profile's curvature (or, for the sine, slope) jumps. An
    /// integrator that stops there keeps its order.
    pub fn breakpoints(&self) -> Vec<f64> {
        self.shape().breakpoints()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn profiles() -> Vec<RoadProfile> {
        ProfileKind::ALL.into_iter().map(|kind| RoadProfile { kind, height: 0.02, length: 0.4, start: 0.5 }).collect()
    }

    #[test]
    fn codes_round_trip() {
        for k in ProfileKind::ALL {
            assert_eq!(ProfileKind::from_code(k.code()), Some(k));
        }
        assert_eq!(ProfileKind::from_code(5), None);
        assert_eq!(ProfileKind::from_code(-1), None);
    }

    #[test]
    fn slope_is_the_derivative_of_the_height() {
        // Centred difference with dx = 1e-6 m: truncation (L / 2 pi)^-3 h dx^2 ~ 1e-11, rounding
        // 1e-16 h / dx ~ 1e-12; 1e-8 is far below any slip (a factor 2 or pi in the slope is 0.05+).
        for p in profiles() {
            for i in 1..200 {
                let x = i as f64 * 0.0075;
                if p.breakpoints().iter().any(|b| (x - b).abs() < 1e-4) {
                    continue;
                }
                let dx = 1e-6;
                let fd = (p.height(x + dx) - p.height(x - dx)) / (2.0 * dx);
                assert!((fd - p.slope(x)).abs() < 1e-8, "{:?} at x = {x}: {fd} vs {}", p.kind, p.slope(x));
            }
        }
    }

    #[test]
    fn shapes() {
        let [flat, step, cleat, sine, plank] = profiles()[..] else { unreachable!() };
        assert_eq!(flat.height(0.7), 0.0);
        assert_eq!(step.height(0.5), 0.0);
        assert!((step.height(0.7) - 0.01).abs() < 1e-15);
        assert_eq!(step.height(0.9), 0.02);
        assert_eq!(step.height(5.0), 0.02);
        assert!((cleat.height(0.7) - 0.02).abs() < 1e-15);
        assert_eq!(cleat.height(0.9), 0.0);
        assert!((sine.height(0.6) - 0.02).abs() < 1e-15);
        assert!(sine.height(1.1).abs() < 1e-15);
        assert_eq!(sine.height(0.4), 0.0);
        // The plank: 0.02 high from 0.5 to 0.9, sharp edges.
        assert_eq!(
            (plank.height(0.49), plank.height(0.51), plank.height(0.89), plank.height(0.91)),
            (0.0, 0.02, 0.02, 0.0)
        );
        assert_eq!(plank.slope(0.7), 0.0);
        // C1 at the ends of the step and the cleat.
        for p in [step, cleat] {
            for b in p.breakpoints() {
                assert!((p.height(b + 1e-9) - p.height(b - 1e-9)).abs() < 1e-12);
                assert!((p.slope(b + 1e-9) - p.slope(b - 1e-9)).abs() < 1e-6);
            }
        }
    }
}
