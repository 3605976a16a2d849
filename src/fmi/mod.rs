//! The FMI 2.0 co-simulation layer: the tire as an [`fmu_kit::FmuModel`] ([`TireModel`]), whose
//! C functions fmu-kit defines in [`exports`].

pub mod exports;
mod model;
pub mod resources;
mod snapshot;

pub use fmu_kit::FmiState;
pub use model::TireModel;
