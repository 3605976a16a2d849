//! The FMI 2.0 co-simulation layer: a thin C boundary ([`exports`]) over one safe instance type.

pub mod exports;
mod instance;
mod logger;
pub mod resources;
mod snapshot;

pub use instance::FmiState;
