//! A quarter car on a point-contact road, to drive the REF tire (`ref_tire`) in co-simulation.
//! No FMI here: this is the physics, as `ref-ring` (ring/) is for the tire.
//!
//! - [`params`]: masses, suspension, gravity, wheel spin, contact penalty, road; validation.
//! - [`road`]: the road profiles (flat, step, cleat, sine), height and slope, from `ref-road`.
//! - [`car`]: the body-hub dynamics, stepped exactly for a held axle force, the contact force,
//!   and the closed-form static equilibrium.
//!
//! Coupling with the tire (docs/cosimulation.md): the tire gives `axle.Fz`, `contact.w` and
//! `contact.dw`; the quarter car gives back `contact.Fz` (from the penetration of the deformed
//! tread into the road) and `hub.az` (the tire takes hub.az + g, so that its ring has weight and
//! inertia). The tire's outputs have no direct feedthrough, the quarter car's `contact.Fz` and
//! `hub.az` do: evaluate the tire first at each communication point.
//!
//! Road mode ([`ContactModel::External`]): a road-mode tire carries the road and its contact. The
//! quarter car then has no contact of its own; it takes only `axle.Fz` and gives the tire its
//! hub's road coordinate, height, velocities and `hub.az`. With [`AxleForce::Extrapolated`] it
//! extrapolates the axle force linearly over each step, and `Outputs::hub_az_mid` is the hub
//! acceleration for the middle of the next step: with both, a road-mode tire couples at second
//! order (docs/road.md, "Co-simulation").

pub mod car;
pub mod params;
pub mod road;

pub use car::{AxleForce, Equilibrium, Inputs, Outputs, QuarterCar, QuarterCarError, State, contact_force};
pub use params::{
    ContactModel, Parameter, ParameterError, QuarterCarParameters, default_ring_mass, default_ring_radius,
};
pub use road::{ProfileKind, RoadProfile};
