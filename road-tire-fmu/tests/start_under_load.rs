//! `init.Fz` and `init.hub.z`: with init.equilibrium the tire finds its own start height under a
//! given axle load on its road, whatever hub.z is, and reports it (docs/road.md, "The FMU";
//! docs/half-car.md, "Start on any road").

mod support;

use support::*;

const RADIUS: f64 = 0.285;
/// The half car's default front axle force [N].
const LOAD: f64 = 3598.3161543973474;

/// A rough road that starts 27.6 mm above the datum: a 4 mm sine of 0.7 m on it, every 5 cm.
/// Written once, for every test of this file (they run in parallel).
fn rough_road() -> String {
    static PATH: std::sync::OnceLock<String> = std::sync::OnceLock::new();
    PATH.get_or_init(|| {
        let path = std::env::temp_dir().join(format!("ref_tire_start_under_load_{}.csv", std::process::id()));
        let mut text = String::from("x,z\n");
        for k in 0..=200 {
            let x = -5.0 + 0.05 * k as f64;
            text += &format!("{x},{}\n", 0.0276 + 0.004 * (std::f64::consts::TAU * x / 0.7).sin());
        }
        std::fs::write(&path, text).unwrap();
        path.display().to_string()
    })
    .clone()
}

/// An instance on the rough road, rolling at 20 m/s with its hub at x = 1.2 m and hub.z far off.
fn on_the_rough_road() -> RoadFmu {
    let fmu = RoadFmu::new();
    assert_eq!(fmu.set_string("road.file", &rough_road()), OK, "{}", last_message());
    assert_eq!(fmu.set_reals(&["hub.x", "hub.z", "hub.vx", "omega"], &[1.2, 0.5, 20.0, 20.0 / RADIUS]), OK);
    fmu
}

#[test]
fn under_init_fz_the_tire_starts_carrying_it_at_the_height_it_reports() {
    let fmu = on_the_rough_road();
    assert_eq!(fmu.setup(0.0), OK);
    assert_eq!(fmu.enter_init(), OK);
    // Without a load the start is at hub.z (0.5 m: clear of the road, the ring hanging on the hub).
    assert_eq!(fmu.get_real("init.hub.z"), 0.5);
    assert!(fmu.get_real("axle.Fz") < 0.0);
    assert_eq!(fmu.set_real("init.Fz", LOAD), OK, "{}", last_message());
    let h = fmu.get_real("init.hub.z");
    // The solver's tolerance, 1e-9 of the load.
    assert!((fmu.get_real("axle.Fz") - LOAD).abs() <= 1e-9 * LOAD, "{}", fmu.get_real("axle.Fz"));
    // About the flat road's 17.9 mm below the unloaded height on the road's height there; the
    // sine under the patch moves it by a fraction of its 4 mm.
    let deflection = fmu.get_real("road.z") + RADIUS - h;
    assert!((deflection - 0.0179).abs() < 2e-3, "{deflection}");
    assert_eq!(fmu.exit_init(), OK, "{}", last_message());
    assert_eq!((fmu.get_real("init.hub.z"), fmu.get_real("hub.z")), (h, h));
    assert!((fmu.get_real("axle.Fz") - LOAD).abs() <= 1e-9 * LOAD);
    // The load is used only in Initialization Mode.
    assert_eq!(fmu.set_real("init.Fz", 2.0 * LOAD), OK);
    // A master that keeps the reported height sees the tire start at rest: after a first step of
    // 1e-4 s (2 mm of road, over which the sine rises by 0.07 mm at most: 20 N at 274 kN/m) the
    // force is within 2 % of the load.
    assert_eq!(fmu.set_reals(&["hub.x", "hub.z"], &[1.2, h]), OK);
    assert_eq!(fmu.do_step(0.0, 1e-4), OK, "{}", last_message());
    assert!((fmu.get_real("axle.Fz") - LOAD).abs() < 0.02 * LOAD, "{}", fmu.get_real("axle.Fz"));
    assert_eq!(fmu.get_real("init.hub.z"), h);
    // A saved state keeps the start height.
    let state = fmu.get_state();
    let bytes = fmu.serialize(state);
    assert!(!bytes.is_empty());
    assert_eq!(fmu.set_state(state), OK);
    assert_eq!(fmu.get_real("init.hub.z"), h);
}

#[test]
fn a_bad_load_is_refused_naming_it() {
    let fmu = on_the_rough_road();
    assert_eq!(fmu.set_real("init.Fz", -1.0), ERROR);
    assert!(
        last_message().contains(
            "init.Fz = -1 is out of range: it must be finite and >= 0 (0: start at hub.z); the value was not set"
        ),
        "{}",
        last_message()
    );
    assert_eq!(fmu.setup(0.0), OK);
    assert_eq!(fmu.enter_init(), OK);
    assert_eq!(fmu.get_real("init.Fz"), 0.0);
    // A load no height carries: refused at initialization, naming it.
    assert_eq!(fmu.set_real("init.Fz", 1e8), OK);
    assert_eq!(fmu.exit_init(), ERROR);
    assert!(
        last_message().contains("init.equilibrium = true, init.Fz = 100000000: no hub height carries"),
        "{}",
        last_message()
    );
}
