//! First-order contact geometry of one tread point against the road (docs/road.md, "Contact").
//!
//! ISO 8855 in the road's frame: x forward along the road, z up, the road datum at z = 0. A point
//! of the tread at the fixed-frame angle phi (from the downward vertical, positive toward the
//! front) sits at hub + (r + w) e_r with e_r = (sin phi, -cos phi); the tangent is
//! e_t = (cos phi, sin phi). A tangential displacement moves material along the surface and does
//! not change its shape, so it does not enter the penetration.

/// A road profile: height above the datum and slope, both at a road coordinate x [m].
pub trait Surface {
    fn height(&self, x: f64) -> f64;
    fn slope(&self, x: f64) -> f64;
    /// Both at once (the road's lookup of x done once where it can be), `cursor` a hint of
    /// where x lies that the road may keep between calls (a lookup near the last one is cheap).
    fn height_and_slope(&self, x: f64, _cursor: &mut usize) -> (f64, f64) {
        (self.height(x), self.slope(x))
    }
    /// The vertical faces (height steps) with x in [x0, x1], as (x, height before, height after).
    fn faces(&self, _x0: f64, _x1: f64, _found: &mut dyn FnMut(f64, f64, f64)) {}
}

impl<T: Surface> Surface for std::sync::Arc<T> {
    fn height(&self, x: f64) -> f64 {
        T::height(self, x)
    }
    fn slope(&self, x: f64) -> f64 {
        T::slope(self, x)
    }
    fn height_and_slope(&self, x: f64, cursor: &mut usize) -> (f64, f64) {
        T::height_and_slope(self, x, cursor)
    }
    fn faces(&self, x0: f64, x1: f64, found: &mut dyn FnMut(f64, f64, f64)) {
        T::faces(self, x0, x1, found)
    }
}

/// The road as the tread meets it (docs/road.md, "Sharp edges"): the upper corner of every
/// vertical face rounded with the radius `min(radius, the face's height)`, the tread's bridging
/// length (`tread.edge_radius`). On the high side within that radius of the face the height is
/// lowered by the quarter circle's drop `rho - sqrt(rho^2 - (rho - u)^2)` (u the distance from
/// the face), and the face is reported up to where the arc begins. Radius 0 is the road itself.
#[derive(Clone, Copy, Debug)]
pub struct RoundedEdges<'a, S: ?Sized> {
    pub road: &'a S,
    pub radius: f64,
}

impl<S: Surface + ?Sized> RoundedEdges<'_, S> {
    /// The face's arc radius, given the heights before and after it.
    fn arc_radius(&self, before: f64, after: f64) -> f64 {
        self.radius.min((after - before).abs())
    }
}

impl<S: Surface + ?Sized> Surface for RoundedEdges<'_, S> {
    fn height(&self, x: f64) -> f64 {
        self.height_and_slope(x, &mut 0).0
    }
    fn slope(&self, x: f64) -> f64 {
        self.height_and_slope(x, &mut 0).1
    }
    fn height_and_slope(&self, x: f64, cursor: &mut usize) -> (f64, f64) {
        let (height, slope) = self.road.height_and_slope(x, cursor);
        if self.radius <= 0.0 {
            return (height, slope);
        }
        // Where two arcs overlap (a plank shorter than two radii), the lower one.
        let (mut drop, mut drop_slope) = (0.0, 0.0);
        self.road.faces(x - self.radius, x + self.radius, &mut |xf, before, after| {
            let rho = self.arc_radius(before, after);
            let ahead = after > before;
            let u = if ahead { x - xf } else { xf - x };
            if u > 0.0 && u < rho {
                let (s, root) = (rho - u, (u * (2.0 * rho - u)).sqrt());
                if rho - root > drop {
                    drop = rho - root;
                    // The arc turns vertical at the face: at most the slope of a vertical face.
                    let steep = s / root.max(s * 1e-12);
                    drop_slope = if ahead { steep } else { -steep };
                }
            }
        });
        (height - drop, slope + drop_slope)
    }
    fn faces(&self, x0: f64, x1: f64, found: &mut dyn FnMut(f64, f64, f64)) {
        self.road.faces(x0, x1, &mut |xf, before, after| {
            let rho = self.arc_radius(before, after);
            if after > before { found(xf, before, after - rho) } else { found(xf, before - rho, after) }
        });
    }
}

/// The flat road at the datum.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FlatRoad;

impl Surface for FlatRoad {
    fn height(&self, _x: f64) -> f64 {
        0.0
    }
    fn slope(&self, _x: f64) -> f64 {
        0.0
    }
}

/// The wheel centre's motion: road coordinate and height [m], their rates [m/s] and the
/// accelerations [m/s^2] (without gravity). Within a communication step the hub follows the
/// quadratic path these give.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct HubMotion {
    pub x: f64,
    pub z: f64,
    pub vx: f64,
    pub vz: f64,
    pub ax: f64,
    pub az: f64,
}

impl HubMotion {
    /// The hub `tau` seconds further along its path.
    pub fn advanced(&self, tau: f64) -> HubMotion {
        HubMotion {
            x: self.x + tau * (self.vx + 0.5 * tau * self.ax),
            z: self.z + tau * (self.vz + 0.5 * tau * self.az),
            vx: self.vx + tau * self.ax,
            vz: self.vz + tau * self.az,
            ..*self
        }
    }

    /// Names and values, for messages about non-finite inputs.
    pub fn named(&self) -> [(&'static str, f64); 6] {
        [
            ("hub.x", self.x),
            ("hub.z", self.z),
            ("hub.vx", self.vx),
            ("hub.vz", self.vz),
            ("hub.ax", self.ax),
            ("hub.az", self.az),
        ]
    }
}

/// What one tread point sees of the road, linearized in the ring's deflection w about the
/// deflection w0 it has now: the penetration is `depth + radial w`, exact for w = w0.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PointGeometry {
    /// Penetration along the road's normal of the tread surface at w0, extrapolated to w = 0
    /// along that normal: `d(w0) - radial w0` [m].
    pub depth: f64,
    /// Its material rate [m/s]: the hub's motion over the road plus the transport of the tread
    /// through the patch by the rolling (the material angle moves at -omega).
    pub depth_rate: f64,
    /// d(penetration)/dw: the component of the road's normal along -e_r.
    pub radial: f64,
    /// The component of the road's normal along e_t: the tangential load per unit normal force.
    pub tangential: f64,
    /// The road's unit normal (x, z), pointing out of the road.
    pub normal: [f64; 2],
    /// The point's x relative to the wheel centre on the undeformed circle [m].
    pub x: f64,
}

/// The geometry of the tread point at `angle` [rad] of a tire of `radius` [m] whose hub is at
/// `hub`, spinning at `omega` [rad/s, positive rolling forward], the ring undeformed (w0 = 0).
/// See [`point_geometry_in_direction`].
pub fn point_geometry(road: &impl Surface, hub: &HubMotion, omega: f64, radius: f64, angle: f64) -> PointGeometry {
    point_geometry_in_direction(road, hub, omega, radius, 0.0, angle.sin_cos(), &mut 0)
}

/// The geometry of the tread point in the direction (sin, cos) of its angle, the ring deflected
/// by `deflection` w0 [m] there (docs/road.md, "Geometry"), with the road's `cursor` of the point
/// (see [`Surface::height_and_slope`]). The penetration is the distance from the tread surface at
/// `hub + (radius + w0) e_r` to the nearest road surface: the road taken as locally plane at the
/// point's x (first order, like the ring), or a vertical face of the road (a sharp edge) if that
/// is nearer, whose normal is horizontal. The road is sampled where the tread is: in the patch w0
/// is of the order of the deflection, as large as a cleat.
#[inline]
pub fn point_geometry_in_direction(
    road: &impl Surface,
    hub: &HubMotion,
    omega: f64,
    radius: f64,
    deflection: f64,
    (sin, cos): (f64, f64),
    cursor: &mut usize,
) -> PointGeometry {
    let reach = radius + deflection;
    let (x, z) = (hub.x + reach * sin, hub.z - reach * cos);
    let (height, slope) = road.height_and_slope(x, cursor);
    // 1 / sqrt(1 + slope^2) (no overflow below |slope| 1e154; the road's slopes are at most 1e12).
    let q = if slope == 0.0 { 1.0 } else { 1.0 / (1.0 + slope * slope).sqrt() };
    let (mut depth, mut normal) = ((height - z) * q, [-slope * q, q]);
    if height > z {
        // Inside the road: a face nearer than the plane is the surface the point meets.
        road.faces(x - depth, x + depth, &mut |xf, before, after| {
            let distance = (x - xf).abs();
            let (low, high) = (before.min(after), before.max(after));
            let on_high_side = (x > xf) == (after > before);
            if distance < depth && on_high_side && z > low && z < high {
                depth = distance;
                normal = [if x > xf { -1.0 } else { 1.0 }, 0.0];
            }
        });
    }
    let (e_r, e_t) = ([sin, -cos], [cos, sin]);
    let dot = |a: [f64; 2], b: [f64; 2]| a[0] * b[0] + a[1] * b[1];
    let (radial, tangential) = (-dot(e_r, normal), dot(e_t, normal));
    // The material point moves at hub velocity - omega r e_t (its angle moves at -omega).
    let depth_rate = -dot([hub.vx, hub.vz], normal) + omega * radius * tangential;
    PointGeometry { depth: depth - radial * deflection, depth_rate, radial, tangential, normal, x: radius * sin }
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Incline(f64);
    impl Surface for Incline {
        fn height(&self, x: f64) -> f64 {
            self.0 * x
        }
        fn slope(&self, _x: f64) -> f64 {
            self.0
        }
    }

    #[test]
    fn flat_road_below_the_hub() {
        let hub = HubMotion { z: 0.29, vz: -0.1, ..Default::default() };
        let g = point_geometry(&FlatRoad, &hub, 0.0, 0.3, 0.0);
        assert!((g.depth - 0.01).abs() < 1e-15);
        assert_eq!((g.radial, g.tangential, g.normal), (1.0, 0.0, [0.0, 1.0]));
        // Moving down at 0.1 m/s deepens the penetration at 0.1 m/s.
        assert!((g.depth_rate - 0.1).abs() < 1e-15);
    }

    #[test]
    fn rolling_compresses_the_leading_half() {
        let hub = HubMotion { z: 0.29, ..Default::default() };
        let (omega, r, phi) = (60.0, 0.3, 0.1);
        let lead = point_geometry(&FlatRoad, &hub, omega, r, phi);
        let trail = point_geometry(&FlatRoad, &hub, omega, r, -phi);
        // The material at phi now sits at phi - omega dt a moment later: a central difference
        // (error (omega dt)^2 / 6 relative, 6e-9 here, plus rounding 1e-17 / 1e-6).
        let dt = 1e-6;
        let at = |tau: f64| point_geometry(&FlatRoad, &hub, omega, r, phi - omega * tau).depth;
        let rate = (at(dt) - at(-dt)) / (2.0 * dt);
        assert!((lead.depth_rate - rate).abs() < 1e-8 * lead.depth_rate.abs(), "{} vs {rate}", lead.depth_rate);
        assert!(lead.depth_rate > 0.0 && trail.depth_rate < 0.0);
    }

    #[test]
    fn a_slope_tilts_the_normal_and_gives_tangential_load() {
        // On a 45 degree incline the point below the hub is pushed back and up.
        let g = point_geometry(&Incline(1.0), &HubMotion { z: 0.29, ..Default::default() }, 0.0, 0.3, 0.0);
        let h = std::f64::consts::FRAC_1_SQRT_2;
        assert!((g.normal[0] + h).abs() < 1e-15 && (g.normal[1] - h).abs() < 1e-15);
        assert!((g.radial - h).abs() < 1e-15 && (g.tangential + h).abs() < 1e-15);
        // The distance to the plane z = x from (0, -0.01) is 0.01 / sqrt 2.
        assert!((g.depth - 0.01 * h).abs() < 1e-15);
    }

    /// A 10 mm step up at x = 0.05.
    struct StepUp;
    impl Surface for StepUp {
        fn height(&self, x: f64) -> f64 {
            if x >= 0.05 { 0.01 } else { 0.0 }
        }
        fn slope(&self, _x: f64) -> f64 {
            0.0
        }
        fn faces(&self, x0: f64, x1: f64, found: &mut dyn FnMut(f64, f64, f64)) {
            if (x0..=x1).contains(&0.05) {
                found(0.05, 0.0, 0.01);
            }
        }
    }

    #[test]
    fn a_sharp_edge_pushes_the_tire_back() {
        // The point at x = 0.052 (2 mm past the face) and 5 mm below the step's top: the face is
        // nearer than the top, so the force is horizontal, backward.
        let r = 0.3;
        let phi: f64 = (0.052f64 / r).asin();
        let hub = HubMotion { z: 0.005 + r * phi.cos(), ..Default::default() };
        let g = point_geometry(&StepUp, &hub, 0.0, r, phi);
        assert!((g.depth - 0.002).abs() < 1e-12, "{}", g.depth);
        assert_eq!(g.normal, [-1.0, 0.0]);
        assert!(g.tangential < 0.0);
        // Further in, the top is nearer.
        let phi: f64 = (0.06f64 / r).asin();
        let hub = HubMotion { z: 0.009 + r * phi.cos(), ..Default::default() };
        let g = point_geometry(&StepUp, &hub, 0.0, r, phi);
        assert!((g.depth - 0.001).abs() < 1e-12 && g.normal == [0.0, 1.0]);
    }

    #[test]
    fn rounded_edges_turn_a_step_into_a_quarter_circle_above_a_shorter_face() {
        let rounded = |radius| RoundedEdges { road: &StepUp, radius };
        let (xf, h, rho) = (0.05, 0.01, 0.004);
        for u in [1e-9, 1e-4, 0.001, 0.002, 0.0035, 0.0039999] {
            let (z, slope) = rounded(rho).height_and_slope(xf + u, &mut 0);
            // On the circle of centre (xf + rho, h - rho) (rounding: 1e-17 m).
            let (dx, dz) = (xf + u - (xf + rho), z - (h - rho));
            assert!((dx.hypot(dz) - rho).abs() < 1e-15, "{u}: {}", dx.hypot(dz));
            // Its slope is the circle's, -dx / dz (a vertical tangent at the face).
            assert!((slope + dx / dz).abs() <= 1e-9 * (dx / dz).abs(), "{u}: {slope} vs {}", -dx / dz);
        }
        // The road itself beyond the arc, before the face, and at radius 0.
        for x in [xf + rho, 0.06, 0.0, xf - 1e-6] {
            assert_eq!(rounded(rho).height_and_slope(x, &mut 0), (StepUp.height(x), 0.0));
        }
        assert_eq!(rounded(0.0).height(xf + 1e-4), h);
        // The face ends where the arc begins; a radius above the step's height is cut to it.
        let faces = |radius| {
            let mut found = Vec::new();
            rounded(radius).faces(0.0, 1.0, &mut |x, before, after| found.push((x, before, after)));
            found
        };
        assert_eq!(faces(rho), vec![(xf, 0.0, h - rho)]);
        assert_eq!(faces(0.02), vec![(xf, 0.0, 0.0)]);
        assert!((rounded(0.02).height(xf + 0.005) - (h - (h - (h * h - 0.005f64.powi(2)).sqrt()))).abs() < 1e-15);
    }

    #[test]
    fn a_rounded_sharp_edge_pushes_the_tire_back_and_up() {
        // A point 2 mm past the face and 2 mm below the top: with a 4 mm radius the face ends
        // 6 mm up, and the point meets the arc, whose normal tilts back by asin(2 / 4) there.
        let r = 0.3;
        let phi: f64 = (0.052f64 / r).asin();
        let hub = HubMotion { z: 0.008 + r * phi.cos(), ..Default::default() };
        let road = RoundedEdges { road: &StepUp, radius: 0.004 };
        let g = point_geometry(&road, &hub, 0.0, r, phi);
        assert!(g.normal[0] < 0.0 && g.normal[1] > 0.0 && g.tangential < 0.0, "{g:?}");
        let tilt = (-g.normal[0]).atan2(g.normal[1]);
        assert!((tilt - 0.5f64.asin()).abs() < 1e-12, "{tilt}");
    }

    /// Flat up to x = 0.0867, then rising at 45 degrees.
    struct RampAt;
    impl Surface for RampAt {
        fn height(&self, x: f64) -> f64 {
            (x - 0.0867).max(0.0)
        }
        fn slope(&self, x: f64) -> f64 {
            if x > 0.0867 { 1.0 } else { 0.0 }
        }
    }

    #[test]
    fn the_road_is_sampled_where_the_deflected_tread_is() {
        // The undeformed point at phi = 0.3 is at x = 0.0887, on the ramp; pulled in by 10 mm it is
        // 3 mm further back, at x = 0.0857, on the flat: the flat road's normal, and the exact
        // distance to it at w = w0 (rounding: 1e-17 m).
        let (r, phi, w0) = (0.3, 0.3f64, -0.01);
        let hub = HubMotion { z: 0.28, ..Default::default() };
        assert!((r * phi.sin() - 0.0887).abs() < 1e-4 && ((r + w0) * phi.sin() - 0.0857).abs() < 1e-4);
        let g = point_geometry_in_direction(&RampAt, &hub, 0.0, r, w0, phi.sin_cos(), &mut 0);
        assert_eq!(g.normal, [0.0, 1.0]);
        let z = hub.z - (r + w0) * phi.cos();
        assert!((g.depth + g.radial * w0 + z).abs() < 1e-16, "{} vs {}", g.depth + g.radial * w0, -z);
        // On the undeformed circle the point sees the ramp.
        let undeformed = point_geometry(&RampAt, &hub, 0.0, r, phi);
        assert!((undeformed.normal[0] + std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-15, "{:?}", undeformed.normal);
    }

    #[test]
    fn the_path_is_quadratic() {
        let hub = HubMotion { x: 1.0, z: 0.3, vx: 10.0, vz: -0.5, ax: 2.0, az: 4.0 };
        let later = hub.advanced(0.5);
        assert_eq!((later.x, later.z, later.vx, later.vz), (6.25, 0.55, 11.0, 1.5));
    }
}
