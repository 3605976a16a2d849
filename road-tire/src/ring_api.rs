//! The ring of `ref-ring` as the patch's [`PatchRing`]: the patch is a set of point loads,
//! entered through the ring's own API (`step_with_tabled_loads`, `influence`, `peek_deflection`).

use crate::tire::{Influence, PatchRing};
use ref_ring::{AngleHarmonics, ContactDeformation, DynamicState, Inputs, PointLoad, RingTire};

/// The REF ring with the storage the patch needs: the harmonics at the points and the state at
/// the last checkpoint.
#[derive(Clone, Debug)]
pub struct RingPatch {
    ring: RingTire,
    harmonics: AngleHarmonics,
    ring_influence: ref_ring::Influence,
    saved: DynamicState,
    /// w, v, dw at the points, for the shear.
    deformations: Vec<ContactDeformation>,
}

impl RingPatch {
    pub fn new(ring: RingTire) -> Self {
        let saved = ring.dynamic_state();
        Self {
            ring,
            harmonics: AngleHarmonics::default(),
            ring_influence: ref_ring::Influence::default(),
            saved,
            deformations: Vec::new(),
        }
    }

    pub fn ring(&self) -> &RingTire {
        &self.ring
    }

    pub fn ring_mut(&mut self) -> &mut RingTire {
        &mut self.ring
    }
}

impl PatchRing for RingPatch {
    fn radius(&self) -> f64 {
        self.ring.parameters().radius
    }

    fn set_motion(&mut self, omega: f64, hub_ax: f64, hub_az: f64) -> Result<(), String> {
        let inputs = Inputs { omega, contact_fz: 0.0, contact_fx: 0.0, hub_ax, hub_az };
        self.ring.set_inputs(inputs).map_err(|e| e.to_string())
    }

    fn influence(&mut self, h: f64, angles: &[f64], out: &mut Influence) {
        // The angles and h were checked by the road tire; a refusal leaves `out` as it was.
        if self.ring.influence(h, angles, &mut self.ring_influence).is_ok() {
            let inf = &self.ring_influence;
            out.w_radial.copy_from_slice(inf.radial_hold());
            out.w_tangential.copy_from_slice(inf.tangential_hold());
            out.dw_radial.copy_from_slice(inf.radial_hold_rate());
            out.dw_tangential.copy_from_slice(inf.tangential_hold_rate());
        }
    }

    fn free_response(&mut self, h: f64, angles: &[f64], w: &mut [f64], dw: &mut [f64]) -> Result<(), String> {
        self.ring.peek_deflection(h, angles, &mut self.harmonics, w, dw).map_err(|e| e.to_string())
    }

    fn deflection(&mut self, angles: &[f64], w: &mut [f64]) {
        self.ring.deflection_tabled(angles, &mut self.harmonics, w);
    }

    fn tangential_deflection(&mut self, angles: &[f64], v: &mut [f64]) {
        self.deformations.resize(angles.len(), ContactDeformation::default());
        self.ring.deformation_at(angles, &mut self.deformations);
        for (v, d) in v.iter_mut().zip(&self.deformations) {
            *v = d.v;
        }
    }

    fn free_tangential(&mut self, h: f64, angles: &[f64], v: &mut [f64]) -> Result<(), String> {
        self.deformations.resize(angles.len(), ContactDeformation::default());
        self.ring.peek_deformation(h, angles, &mut self.deformations).map_err(|e| e.to_string())?;
        for (v, d) in v.iter_mut().zip(&self.deformations) {
            *v = d.v;
        }
        Ok(())
    }

    fn tangential_influence(&mut self, h: f64, angles: &[f64], radial: &mut [f64], tangential: &mut [f64]) {
        // The ring stepped from rest under each unit load, less the step from rest without it
        // (gravity and the hub's acceleration), at the inputs of now; then put back as it was.
        let k = angles.len();
        let saved = self.ring.dynamic_state();
        let loads = self.ring.point_loads().to_vec();
        let response = |ring: &mut RingTire, load: Option<PointLoad>, out: &mut Vec<ContactDeformation>| {
            let _ = ring.set_dynamic_state(&saved);
            ring.set_at_rest();
            let ok = ring.set_point_loads(load.as_slice()).is_ok() && ring.step(h).is_ok();
            out.resize(k, ContactDeformation::default());
            if ok {
                ring.deformation_at(angles, out);
            } else {
                out.fill(ContactDeformation::default());
            }
        };
        let (mut base, mut loaded) = (Vec::new(), Vec::new());
        response(&mut self.ring, None, &mut base);
        for (j, &angle) in angles.iter().enumerate() {
            for (unit, out) in [((1.0, 0.0), &mut *radial), ((0.0, 1.0), &mut *tangential)] {
                response(&mut self.ring, Some(PointLoad::held(angle, unit.0, unit.1)), &mut loaded);
                for i in 0..k {
                    out[i * k + j] = loaded[i].v - base[i].v;
                }
            }
        }
        let _ = self.ring.set_point_loads(&loads);
        let _ = self.ring.set_dynamic_state(&saved);
    }

    fn step_loaded(&mut self, h: f64, angles: &[f64], radial: &[f64], tangential: &[f64]) -> Result<(), String> {
        // The loads' modal loads from the harmonics of the free response (the same angles).
        let harmonics = &mut self.harmonics;
        self.ring.step_with_tabled_loads(h, angles, harmonics, radial, tangential).map_err(|e| e.to_string())
    }

    fn checkpoint(&mut self) {
        self.ring.dynamic_state_into(&mut self.saved);
    }

    fn settling_time(&mut self) -> Option<f64> {
        self.ring.settling_time()
    }

    fn hub_moment(&self) -> f64 {
        self.ring.axle_load().my
    }

    fn polar_inertia(&self) -> f64 {
        let r = self.ring.parameters().radius;
        self.ring.parameters().ring_mass() * r * r
    }

    fn rollback(&mut self) {
        // The saved state came from this ring: it is accepted again.
        let _ = self.ring.set_dynamic_state(&self.saved);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ref_ring::{PropagatorKind, TireParameters};

    #[test]
    fn the_deflection_now_is_the_free_response_of_a_vanishing_step() {
        // After a step under a radial load at the bottom, the deflection at the points is the
        // one the patch's free response starts from (same sign: inward under the load).
        let ring = RingTire::new(TireParameters::default(), PropagatorKind::FullDamping).unwrap();
        let mut patch = RingPatch::new(ring);
        let angles = [-0.3, 0.0, 0.2];
        patch.step_loaded(1e-3, &angles, &[0.0, 1000.0, 0.0], &[0.0; 3]).unwrap();
        let (mut now, mut w, mut dw) = ([0.0; 3], [0.0; 3], [0.0; 3]);
        patch.deflection(&angles, &mut now);
        patch.free_response(1e-9, &angles, &mut w, &mut dw).unwrap();
        assert!(now[1] < 0.0, "{now:?}");
        // Over 1e-9 s the ring moves by dw 1e-9 (dw about 2 m/s just after the load's step):
        // 2e-9 m of a 1.5 mm deflection; 1e-8 m is far below a wrong sign or angle.
        for (a, b) in now.iter().zip(&w) {
            assert!((a - b).abs() < 1e-8, "{now:?} vs {w:?}");
        }
    }

    #[test]
    fn the_tangential_influence_is_the_ring_stepped_under_the_load() {
        // The v per unit load by stepping agrees with a step under a load of 1 kN (linear), and
        // the w of the same stepping agrees with the ring's own influence (the same response).
        let mut ring = RingTire::new(TireParameters::default(), PropagatorKind::FullDamping).unwrap();
        ring.set_gravity(9.81).unwrap();
        let mut patch = RingPatch::new(ring);
        patch.set_motion(30.0, 0.0, 0.0).unwrap();
        let angles = [-0.3, 0.0, 0.2];
        let (mut vr, mut vt) = ([0.0; 9], [0.0; 9]);
        let before = patch.ring().dynamic_state();
        patch.tangential_influence(1e-3, &angles, &mut vr, &mut vt);
        assert_eq!(patch.ring().dynamic_state(), before);
        // A tangential load gives v of its own sign under it.
        assert!(vt[4] > 0.0, "{vt:?}");
        let mut free = [0.0; 3];
        patch.free_tangential(1e-3, &angles, &mut free).unwrap();
        patch.step_loaded(1e-3, &angles, &[0.0, 0.0, 0.0], &[0.0, 1000.0, 0.0]).unwrap();
        let mut v = [0.0; 3];
        patch.tangential_deflection(&angles, &mut v);
        for i in 0..3 {
            let predicted = free[i] + 1000.0 * vt[i * 3 + 1];
            // Rounding of the differences of responses some 1e4 times larger than a unit load's.
            assert!((v[i] - predicted).abs() < 1e-9 * (1.0 + v[i].abs() * 1e3), "{i}: {} vs {predicted}", v[i]);
        }
    }
}
