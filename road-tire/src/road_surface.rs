//! A road of `ref-road` as the patch's [`Surface`], with its vertical faces found once.

use crate::geometry::Surface;
use ref_road::{Road, Shape};

/// A road and its height steps (sharp edges), sorted by x.
#[derive(Clone, Debug)]
pub struct RoadSurface {
    road: Road,
    /// (x, height before, height after) of every step in height.
    faces: Vec<(f64, f64, f64)>,
    /// The points (x, z) of a polyline road, for one search per [`Surface::height_and_slope`].
    polyline: Option<(Vec<f64>, Vec<f64>)>,
    /// The polyline is an OpenCRG track's, used inside its grid only (beyond it the file's
    /// border mode decides).
    inside_only: bool,
}

impl RoadSurface {
    pub fn new(road: Road) -> Self {
        // A breakpoint is a face where the heights just before and after it differ by more than
        // the slope there could make over the offset (a continuous corner is not a face).
        let faces = road
            .breakpoints()
            .into_iter()
            .filter_map(|x| {
                let e = 1e-9 * x.abs().max(1.0);
                let (before, after) = (road.height(x - e), road.height(x + e));
                let continuous =
                    (after - before).abs() <= 4.0 * e * (1.0 + road.slope(x - e).abs() + road.slope(x + e).abs());
                (!continuous).then_some((x, before, after))
            })
            .collect();
        let (polyline, inside_only) = match road.shape() {
            Shape::PolyLine(p) => (Some((p.x().to_vec(), p.z().to_vec())), false),
            // A track linear between its cross sections is, inside the grid, the poly line
            // through them: the same heights to rounding (1e-16 m), at a poly line's cost.
            Shape::Crg(t) if t.piecewise_linear() => (Some((t.nodes().to_vec(), t.node_heights().to_vec())), true),
            _ => (None, false),
        };
        Self { road, faces, polyline, inside_only }
    }

    pub fn road(&self) -> &Road {
        &self.road
    }
}

impl Surface for RoadSurface {
    fn height(&self, x: f64) -> f64 {
        self.road.height(x)
    }

    fn slope(&self, x: f64) -> f64 {
        finite_slope(self.road.slope(x))
    }

    fn height_and_slope(&self, x: f64, cursor: &mut usize) -> (f64, f64) {
        let Some((xs, zs)) = &self.polyline else {
            return (self.height(x), self.slope(x));
        };
        // PolyLine::height and ::slope of ref-road (to the bit), with the segment found once:
        // segment i from x_{i-1} (excluded) to x_i; the end heights held outside, slope 0 there.
        // The cursor is the last segment: a few steps forward from it, else a binary search.
        let last = xs.len() - 1;
        if self.inside_only && !(x > xs[0] && x <= xs[last]) {
            return (self.height(x), self.slope(x));
        }
        let (height, slope) = if x > xs[0] && x <= xs[last] {
            let mut i = (*cursor).clamp(1, last);
            if xs[i - 1] < x {
                for _ in 0..SEGMENT_STEPS {
                    if xs[i] >= x {
                        break;
                    }
                    i += 1;
                }
            }
            if !(xs[i - 1] < x && x <= xs[i]) {
                i = xs.partition_point(|&p| p < x);
            }
            *cursor = i;
            let (x0, x1, z0, z1) = (xs[i - 1], xs[i], zs[i - 1], zs[i]);
            (z0 + (z1 - z0) * ((x - x0) / (x1 - x0)), (z1 - z0) / (x1 - x0))
        } else if x.is_nan() {
            (f64::NAN, 0.0)
        } else if x <= xs[0] {
            (zs[0], 0.0)
        } else {
            (zs[last], 0.0)
        };
        (height + self.road.offset(), finite_slope(slope))
    }

    fn faces(&self, x0: f64, x1: f64, found: &mut dyn FnMut(f64, f64, f64)) {
        let first = self.faces.partition_point(|f| f.0 < x0);
        for &(x, before, after) in self.faces[first..].iter().take_while(|f| f.0 <= x1) {
            found(x, before, after);
        }
    }
}

/// The segments a polyline lookup steps forward from its cursor before it searches.
const SEGMENT_STEPS: usize = 4;

/// A rounded edge turns vertical at its end: the normal there is horizontal, which a large finite
/// slope gives without an infinity.
fn finite_slope(s: f64) -> f64 {
    if s.is_finite() { s } else { 1e12f64.copysign(s) }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ref_road::{Plank, Shape};

    #[test]
    fn a_sharp_plank_has_two_faces_and_a_bevelled_one_none() {
        let sharp = Plank { height: 0.01, start: 1.0, length: 0.02, bevel_edge_length: 0.0, edge_rounded: false };
        let surface = RoadSurface::new(Road::new(Shape::Plank(sharp)));
        let mut faces = Vec::new();
        surface.faces(0.0, 2.0, &mut |x, b, a| faces.push((x, b, a)));
        assert_eq!(faces, vec![(1.0, 0.0, 0.01), (1.02, 0.01, 0.0)]);
        let bevelled = Plank { bevel_edge_length: 0.01, ..sharp };
        let surface = RoadSurface::new(Road::new(Shape::Plank(bevelled)));
        let mut count = 0;
        surface.faces(0.0, 2.0, &mut |_, _, _| count += 1);
        assert_eq!(count, 0);
    }

    #[test]
    fn a_sharp_plank_met_with_rounded_edges_is_the_teimorbit_plank_with_rounded_edges() {
        // ref-road's EDGE_ROUNDED plank, written apart from RoundedEdges: the same heights and
        // slopes (rounding: 1e-17 m; the slopes 1e-12 relative, away from the vertical tangents)
        // and faces up to where the arcs begin (its faces are found 1e-9 m into the arcs, whose
        // height there is sqrt(2 rho 1e-9) = 3.2e-6 m).
        use crate::geometry::RoundedEdges;
        let sharp = Plank { height: 0.01, start: 1.0, length: 0.02, bevel_edge_length: 0.0, edge_rounded: false };
        let sharp = RoadSurface::new(Road::new(Shape::Plank(sharp)));
        let met = RoundedEdges { road: &sharp, radius: 0.005 };
        let rounded = Plank {
            bevel_edge_length: 0.005,
            edge_rounded: true,
            ..*match sharp.road().shape() {
                Shape::Plank(p) => p,
                _ => unreachable!(),
            }
        };
        let rounded = RoadSurface::new(Road::new(Shape::Plank(rounded)));
        for i in 0..=400 {
            let x = 0.99 + i as f64 * 1e-4 + 3e-7;
            let ((z, slope), (z_ref, slope_ref)) =
                (met.height_and_slope(x, &mut 0), rounded.height_and_slope(x, &mut 0));
            assert!((z - z_ref).abs() < 1e-16, "height at {x}: {z} vs {z_ref}");
            assert!(
                (slope - slope_ref).abs() <= 1e-12 * slope_ref.abs().max(1.0),
                "slope at {x}: {slope} vs {slope_ref}"
            );
        }
        let faces = |surface: &dyn Surface| {
            let mut found = Vec::new();
            surface.faces(0.0, 2.0, &mut |x, before, after| found.push([x, before, after]));
            found
        };
        let (met_faces, rounded_faces) = (faces(&met), faces(&rounded));
        assert_eq!(met_faces, vec![[1.0, 0.0, 0.005], [1.02, 0.005, 0.0]]);
        assert_eq!(rounded_faces.len(), 2);
        for (a, b) in met_faces.iter().zip(&rounded_faces) {
            assert!(a.iter().zip(b).all(|(a, b)| (a - b).abs() < 4e-6), "{a:?} vs {b:?}");
        }
    }

    #[test]
    fn an_opencrg_track_gives_the_heights_and_slopes_of_its_road() {
        // Inside the grid the poly line through the cross sections; to rounding of heights of
        // order 0.1 m (1e-16 m) and of their differences over 1 cm (1e-13 in the slope).
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/data/opencrg/");
        for (name, v) in [("belgian_block", 0.21), ("handmade_sloped", -0.4), ("handmade_banked", 1.2)] {
            let road = Road::from_file(format!("{dir}{name}.crg")).unwrap().on_track(v).unwrap();
            let (u0, u1) = road.extent().unwrap();
            let surface = RoadSurface::new(road.clone());
            assert!(surface.polyline.is_some(), "{name}");
            let mut cursor = 0;
            for i in 0..=3000 {
                let x = u0 - 0.5 + (u1 - u0 + 1.0) * i as f64 / 3000.0;
                let (height, slope) = surface.height_and_slope(x, &mut cursor);
                assert!((height - road.height(x)).abs() < 1e-12, "{name} height at {x}");
                assert!((slope - road.slope(x)).abs() < 1e-9 * (1.0 + slope.abs()), "{name} slope at {x}");
            }
        }
    }

    #[test]
    fn a_polyline_gives_height_and_slope_at_once_as_apart() {
        // To the bit, at the points, between them, outside and at NaN, with an offset.
        let shape =
            Shape::PolyLine(ref_road::PolyLine::new(vec![0.0, 0.5, 0.7, 1.0], vec![0.0, 0.01, -0.02, 0.0]).unwrap());
        let surface = RoadSurface::new(Road::new(shape).with_offset(0.003));
        let xs = [-1.0, 0.0, 1e-9, 0.25, 0.5, 0.5 + 1e-12, 0.6, 0.7, 0.99, 1.0, 1.5, f64::NAN];
        // From every cursor (the last segment, or none), forward and backward.
        for cursor in 0..6 {
            for x in xs.iter().chain(xs.iter().rev()) {
                let mut cursor = cursor;
                let (height, slope) = surface.height_and_slope(*x, &mut cursor);
                assert_eq!(height.to_bits(), surface.height(*x).to_bits(), "height at {x}");
                assert_eq!(slope.to_bits(), surface.slope(*x).to_bits(), "slope at {x}");
            }
        }
        // A fine polyline walked in order, with one cursor.
        let x: Vec<f64> = (0..200).map(|i| i as f64 * 0.005).collect();
        let z: Vec<f64> = x.iter().map(|x| (7.0 * x).sin() * 0.01).collect();
        let surface = RoadSurface::new(Road::new(Shape::PolyLine(ref_road::PolyLine::new(x, z).unwrap())));
        let mut cursor = 0;
        for i in 0..400 {
            let x = -0.01 + i as f64 * 0.0026;
            let (height, slope) = surface.height_and_slope(x, &mut cursor);
            assert_eq!((height.to_bits(), slope.to_bits()), (surface.height(x).to_bits(), surface.slope(x).to_bits()));
        }
        assert_ne!(surface.height_and_slope(0.6, &mut 0).1, 0.0);
    }
}
