//! The one place where the project's ISO 8855 convention meets the paper's frame.
//!
//! ISO 8855: x forward, z up, y to the left, positive wheel spin = rolling forward.
//! Paper (Sec. 2): x forward, z down, phi from the downward vertical with x = r sin phi; its
//! positive Omega moves the bottom of the ring forward relative to the hub, a wheel rolling
//! backward. The map is a mirror of z: x, phi, the tangential direction and the radial direction
//! are shared, while z and the spin change sign:
//!
//! ```text
//! Omega_paper = -omega,  f = contact.Fz,  F_t = contact.Fx,  a_paper = (hub.ax, -hub.az),
//! axle.Fx = X_paper,  axle.Fz = -Z_paper,  axle.My = -T_paper,
//! ```
//!
//! where T_paper is the sidewall torque on the hub in the direction of increasing phi.

use super::tire::TireError;
use num_complex::Complex64;

/// The inputs of a step, in ISO 8855.
///
/// The fields set together (the contact forces, the hub accelerations) are not next to each
/// other in memory: the step then reads each as fmi2SetReal wrote it, with its own load, not
/// with a wider load over two that would wait for both stores to retire (a store-to-load
/// forward that fails). FMU states name the fields, so the order is free.
///
/// `repr(C)`: each field at 8 bytes times its [`Input`]'s number, so that setting one input by
/// its number is one store (no jump table).
#[derive(
    Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize, bytemuck::Pod, bytemuck::Zeroable,
)]
#[repr(C)]
pub struct Inputs {
    /// Radial contact force at the contact point [N], positive when the road pushes the tread
    /// toward the hub.
    pub contact_fz: f64,
    /// Hub acceleration, forward [m/s^2].
    pub hub_ax: f64,
    /// Wheel spin [rad/s], positive = rolling forward.
    pub omega: f64,
    /// Tangential contact force at the contact point [N], along the ring's tangent, positive
    /// pointing forward (+x when the contact angle is 0).
    pub contact_fx: f64,
    /// Hub acceleration, upward [m/s^2].
    pub hub_az: f64,
}

impl Inputs {
    /// The case of Sec. 4.3 and 5.3: 10 kN at the bottom of a ring spinning at 200 rad/s.
    pub fn paper_case() -> Self {
        Self { omega: 200.0, contact_fz: 1e4, ..Default::default() }
    }

    /// Names and values, for messages about non-finite inputs.
    pub fn named(&self) -> [(&'static str, f64); 5] {
        [
            ("omega", self.omega),
            ("contact.Fz", self.contact_fz),
            ("contact.Fx", self.contact_fx),
            ("hub.ax", self.hub_ax),
            ("hub.az", self.hub_az),
        ]
    }

    /// The value of one input.
    pub fn get(&self, input: Input) -> f64 {
        match input {
            Input::Omega => self.omega,
            Input::ContactFz => self.contact_fz,
            Input::ContactFx => self.contact_fx,
            Input::HubAx => self.hub_ax,
            Input::HubAz => self.hub_az,
        }
    }

    #[inline]
    fn field(&mut self, input: Input) -> &mut f64 {
        &mut bytemuck::cast_mut::<Inputs, [f64; 5]>(self)[input as usize]
    }

    /// self + rate * dt, componentwise, except omega: the ring speed is held over a step.
    pub fn advanced(&self, rate: &Inputs, dt: f64) -> Inputs {
        Inputs {
            omega: self.omega,
            contact_fz: self.contact_fz + rate.contact_fz * dt,
            contact_fx: self.contact_fx + rate.contact_fx * dt,
            hub_ax: self.hub_ax + rate.hub_ax * dt,
            hub_az: self.hub_az + rate.hub_az * dt,
        }
    }
}

/// One field of [`Inputs`], numbered by its place there ([`Self::number`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[repr(u8)]
pub enum Input {
    Omega = 2,
    ContactFz = 0,
    ContactFx = 3,
    HubAx = 1,
    HubAz = 4,
}

impl Input {
    /// Every input, in the order of the FMU's variables.
    pub const ALL: [Input; 5] = [Input::Omega, Input::ContactFz, Input::ContactFx, Input::HubAx, Input::HubAz];

    /// The input's place in [`Inputs`]: a small number that names it (an importer's slot).
    pub fn number(self) -> u8 {
        self as u8
    }

    /// The input of a [`Self::number`]; None past the last.
    #[inline]
    pub fn of_number(number: u8) -> Option<Input> {
        Input::ALL.into_iter().find(|input| input.number() == number)
    }
}

/// What the next step is driven by: the inputs, their rates (first-order hold) and gravity.
/// Every value is finite. Gravity is not folded into `inputs`: hub.az is kept as set, and
/// [`Self::felt`] adds gravity where the ring feels it.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct StepInputs {
    inputs: Inputs,
    input_rates: Inputs,
    gravity: f64,
}

fn check_finite(inputs: &Inputs) -> Result<(), TireError> {
    // x * 0 is 0 for finite x and NaN otherwise: one branch for the five (on every step's path).
    let i = inputs;
    if (i.omega * 0.0 + i.contact_fz * 0.0) + (i.contact_fx * 0.0 + i.hub_ax * 0.0) + i.hub_az * 0.0 == 0.0 {
        return Ok(());
    }
    Err(non_finite(inputs))
}

#[cold]
fn non_finite(inputs: &Inputs) -> TireError {
    let (name, value) = inputs.named().into_iter().find(|(_, v)| !v.is_finite()).unwrap_or(("?", f64::NAN));
    TireError::NonFiniteInput { name, value }
}

fn check_value(name: &'static str, value: f64) -> Result<(), TireError> {
    if value.is_finite() { Ok(()) } else { Err(TireError::NonFiniteInput { name, value }) }
}

impl StepInputs {
    /// Held inputs without rates or gravity. Rejected if any is not finite.
    pub fn new(inputs: Inputs) -> Result<Self, TireError> {
        check_finite(&inputs)?;
        Ok(Self { inputs, ..Default::default() })
    }

    /// Inputs, rates and gravity, as [`Self::inputs`], [`Self::input_rates`] and
    /// [`Self::gravity`] return them. Rejected if any is not finite.
    pub fn with_rates(inputs: Inputs, input_rates: Inputs, gravity: f64) -> Result<Self, TireError> {
        check_finite(&inputs)?;
        check_finite(&input_rates)?;
        check_value("gravity", gravity)?;
        Ok(Self { inputs, input_rates, gravity })
    }

    /// The inputs as set (hub.az without gravity).
    pub fn inputs(&self) -> &Inputs {
        &self.inputs
    }

    pub fn input_rates(&self) -> &Inputs {
        &self.input_rates
    }

    /// Gravitational acceleration [m/s^2], downward (-z ISO 8855).
    pub fn gravity(&self) -> f64 {
        self.gravity
    }

    /// Sets every input. Rejected, leaving all unchanged, if any is not finite.
    pub fn set_inputs(&mut self, inputs: Inputs) -> Result<(), TireError> {
        check_finite(&inputs)?;
        self.inputs = inputs;
        Ok(())
    }

    /// Sets one input. Rejected if it is not finite.
    #[inline]
    pub fn set(&mut self, input: Input, value: f64) -> Result<(), TireError> {
        if !value.is_finite() {
            return Err(Self::non_finite_field(input, value));
        }
        *self.inputs.field(input) = value;
        Ok(())
    }

    #[cold]
    fn non_finite_field(input: Input, value: f64) -> TireError {
        let mut named = Inputs::default();
        *named.field(input) = value;
        non_finite(&named)
    }

    /// Sets every rate (see [`super::tire::RingTire::set_input_rates`]).
    pub fn set_input_rates(&mut self, rates: Inputs) -> Result<(), TireError> {
        check_finite(&rates)?;
        self.input_rates = rates;
        Ok(())
    }

    /// Sets the rate of one input.
    pub fn set_rate(&mut self, input: Input, value: f64) -> Result<(), TireError> {
        if !value.is_finite() {
            return Err(Self::non_finite_field(input, value));
        }
        *self.input_rates.field(input) = value;
        Ok(())
    }

    /// Every rate zero: the inputs are held over the next step.
    pub fn clear_input_rates(&mut self) {
        self.input_rates = Inputs::default();
    }

    /// True if a rate is set (a step ramps the inputs).
    #[inline]
    pub(crate) fn ramped(&self) -> bool {
        // Some rate is neither +0 nor -0 (every rate is finite): the bits but the sign, at once.
        let r = &self.input_rates;
        let bits = r.omega.to_bits() | r.contact_fz.to_bits() | r.contact_fx.to_bits() | r.hub_ax.to_bits();
        (bits | r.hub_az.to_bits()) << 1 != 0
    }

    /// Sets gravity [m/s^2] (downward). Rejected if it is not finite.
    pub fn set_gravity(&mut self, gravity: f64) -> Result<(), TireError> {
        check_value("gravity", gravity)?;
        self.gravity = gravity;
        Ok(())
    }

    /// The inputs the ring feels. In the hub's frame the ring feels -m (a_hub + g z_up) (z up,
    /// ISO 8855), so gravity adds to hub.az: with hub.az = 0 the ring sags toward the road and
    /// pulls the hub down by its weight. Refused if the sum overflows.
    #[inline]
    pub(crate) fn felt(&self, inputs: &Inputs) -> Result<Inputs, TireError> {
        let hub_az = inputs.hub_az + self.gravity;
        // x * 0 is 0 for finite x and NaN otherwise (shorter than is_finite's test of the bits).
        if hub_az * 0.0 != 0.0 {
            return Err(TireError::GravityOverflow { hub_az: inputs.hub_az, gravity: self.gravity });
        }
        Ok(Inputs { hub_az, ..*inputs })
    }

    /// The inputs at the end of a step of h (ramped; omega held), checked.
    pub(crate) fn advanced(&self, h: f64) -> Result<Inputs, TireError> {
        let end = self.inputs.advanced(&self.input_rates, h);
        check_finite(&end)?;
        Ok(end)
    }

    /// Takes the end inputs of an accepted step.
    pub(crate) fn advance_to(&mut self, end: Inputs) {
        self.inputs = end;
    }
}

/// Loads in the paper's frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct PaperLoads {
    /// Omega of the paper [rad/s].
    pub omega: f64,
    /// f of Eq. 20 [N]: radial, toward the hub.
    pub radial: f64,
    /// Tangential force in the direction of increasing phi [N].
    pub tangential: f64,
    /// Hub acceleration as a_z + i a_x in the paper's axes [m/s^2].
    pub hub_acceleration: Complex64,
}

pub(crate) fn to_paper(inputs: &Inputs) -> PaperLoads {
    PaperLoads {
        omega: -inputs.omega,
        radial: inputs.contact_fz,
        tangential: inputs.contact_fx,
        hub_acceleration: Complex64::new(-inputs.hub_az, inputs.hub_ax),
    }
}

/// Ring speed in the paper's frame from the ISO wheel spin.
pub fn paper_omega(omega_iso: f64) -> f64 {
    -omega_iso
}

/// Force and moment of the tire on the hub, ISO 8855 [N], [N m].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AxleLoad {
    pub fx: f64,
    pub fz: f64,
    pub my: f64,
}

/// From the paper's hub force Z + i X and torque T (direction of increasing phi).
pub(crate) fn axle_to_iso(force_z_plus_i_x: Complex64, torque: f64) -> AxleLoad {
    AxleLoad { fx: force_z_plus_i_x.im, fz: -force_z_plus_i_x.re, my: -torque }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_input_is_set_in_its_own_field_and_found_by_its_number() {
        for (k, &input) in Input::ALL.iter().enumerate() {
            let mut inputs = StepInputs::default();
            let value = 10.0 + k as f64;
            inputs.set(input, value).unwrap();
            // Only that field changed (get names the fields one by one).
            for &other in &Input::ALL {
                let expected = if other == input { value } else { 0.0 };
                assert_eq!(inputs.inputs().get(other), expected, "{input:?} set, {other:?} read");
            }
            assert_eq!(Input::of_number(input.number()), Some(input));
        }
        assert_eq!(Input::of_number(5), None);
    }
}
