//! The REF ring on a road: the road-mode tire (docs/road.md). No FMI here.
//!
//! - [`params`]: the tread (`tread.k`, `tread.c`) and its discretization (`contact.points`,
//!   `contact.arc`, `contact.h`), with defaults and validation.
//! - [`geometry`]: the first-order geometry of a tread point against the road, and the hub's
//!   path over a communication step.
//! - [`solve`]: the implicit active-set solve of the tread forces over a substep.
//! - [`shear`]: the tread in shear (bristles with Coulomb friction), solved implicitly too.
//! - [`tire`]: [`RoadTire`], the ring with its contact patch, stepped in substeps.
//!
//! The patch is a set of point loads on the ring, entered through the ring's own API
//! ([`PatchRing`]); nothing of the ring is copied here.

pub mod geometry;
pub mod params;
pub mod ring_api;
pub mod road_surface;
pub mod shear;
pub mod solve;
pub mod statics;
pub mod tire;

pub use geometry::{FlatRoad, HubMotion, PointGeometry, RoundedEdges, Surface, point_geometry};
pub use params::{ContactParameter, ContactParameterError, ContactParameters, ShearParameters, WheelParameters};
pub use ring_api::RingPatch;
pub use road_surface::RoadSurface;
pub use statics::SettleUnderLoadError;
pub use tire::{Influence, PatchOutputs, PatchRing, RoadTire, RoadTireError, WheelState, slip};
