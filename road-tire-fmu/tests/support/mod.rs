//! What the road tire's reliability tests share: the model for fmu-kit's in-process harness,
//! road.file by name, and the road files (roads/ of the workspace, and the broken ones in
//! tests/roads/).

#![allow(dead_code)]

use fmu_kit::testing::{Conformance, Fmu};
use std::path::PathBuf;

#[allow(unused_imports)]
pub use fmu_kit::testing::{ERROR, OK, WARNING, last_message, take_messages};

pub struct Road;

impl Conformance for Road {
    type Model = ref_tire_road::RoadTireModel;

    fn guid() -> String {
        ref_tire_road::guid().to_owned()
    }

    const STEP: f64 = 1e-3;
}

pub type RoadFmu = Fmu<Road>;

/// The workspace's example roads.
pub fn roads() -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../roads"))
}

/// The broken road files of the tests.
pub fn broken_roads() -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/roads"))
}

/// An example road by its absolute path.
pub fn road(name: &str) -> String {
    roads().join(name).display().to_string()
}

/// Every Real output, bit for bit.
pub fn output_bits(fmu: &RoadFmu) -> Vec<u64> {
    fmu.outputs().unwrap_or_else(|_| panic!("outputs: {}", last_message())).iter().map(|v| v.to_bits()).collect()
}
