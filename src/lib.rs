pub mod physics;
pub mod variables;
