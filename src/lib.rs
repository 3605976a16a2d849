pub mod fmi;
pub mod model_description;
pub mod physics;
pub mod variables;
