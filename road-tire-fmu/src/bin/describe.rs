//! `ref-tire-road-describe`: the road-mode tire FMU's generated files as JSON, for fmu-build
//! (see `fmu_kit::describe`).

use std::process::ExitCode;

use fmu_kit::describe::Describe;
use fmu_kit::{Generated, ModelInfo, TableError};
use ref_tire_road::description::INFO;

struct RoadTire;

impl Describe for RoadTire {
    const INFO: ModelInfo<'static> = INFO;
    const DOCUMENTATION: &'static [&'static str] = &[
        "The ring-on-elastic-foundation (REF) tire model of Wei, Nasdala and Rothert, J. Sound Vib. \
         320 (2009) 145-162, on a road: a tread of radial springs and dampers at contact points \
         over the lower arc, solved implicitly with the ring's exact propagator in substeps.",
        "Inputs: the wheel-centre motion (hub.x, hub.z, hub.vx, hub.vz, hub.ax, hub.az) and the \
         spin omega. Parameters road.file: a TeimOrbit .rdf, CSV or OpenCRG .crg road, and road.v: \
         the track on an OpenCRG road. Outputs: the axle forces \
         and moment, the road force on the tire, the patch's centre, length and penetration, the \
         road height and the ring profile ring.w[1..72]. The outputs have no direct feedthrough.",
        "docs/road.md of the ref-tire source repository documents the equations, the defaults and \
         how to wire the FMU into a vehicle model.",
    ];

    fn generated() -> Result<Generated, TableError> {
        Generated::of(&Self::INFO, ref_tire_road::table())
    }
}

fn main() -> ExitCode {
    fmu_kit::describe::main::<RoadTire>()
}
