//! The ISO 8608 classification of a profile: generated roads of every class come back as their
//! class, with G_d(n0) and w within the estimator's scatter.

use ref_road::iso8608::{self, RoadClass};
use ref_road::{Road, classify_road};

#[test]
fn generated_roads_of_every_class_come_back_as_their_class_for_ten_seeds() {
    let mut worst: f64 = 0.0;
    for class in RoadClass::ALL {
        for seed in 0..10 {
            let road = iso8608::generate(class, 500.0, 0.05, seed).unwrap();
            let fit = classify_road(&road).unwrap();
            assert_eq!(fit.class, class, "seed {seed}: {fit:?}");
            // The band: 500 m at 0.05 m gives 2048-sample (102.4 m) segments, 8 of them, from
            // 2 / 102.4 m to 1 / (4 * 0.05 m) cycles/m.
            assert_eq!((fit.segment_length, fit.segments), (102.4, 8));
            assert_eq!(fit.band, (2.0 / 102.4, 5.0));
            // The scatter of the fitted log G_d(n0): the mean of the log band averages, each of
            // K lines in S segments with a relative variance 1.5 / (K S) (a Hann window's
            // equivalent noise bandwidth is 1.5 lines, so K lines are K / 1.5 independent ones).
            // Four standard deviations, plus 2 % for the generator's discrete lines.
            let b = fit.bands.len() as f64;
            let variance: f64 =
                fit.bands.iter().map(|&(_, _, k)| 1.5 / (k as f64 * fit.segments as f64)).sum::<f64>() / (b * b);
            let tolerance = 4.0 * variance.sqrt() + 0.02;
            let error = (fit.reference_psd / class.reference_psd()).ln().abs();
            assert!(
                error < tolerance,
                "{class} seed {seed}: G_d(n0) {} vs {}, tolerance {tolerance}",
                fit.reference_psd,
                class.reference_psd()
            );
            assert!((fit.waviness - 2.0).abs() < 0.15, "{class} seed {seed}: w = {}", fit.waviness);
            worst = worst.max(error / tolerance);
        }
    }
    eprintln!("largest error / tolerance: {worst}");
}

#[test]
fn a_level_or_short_road_is_refused() {
    assert!(classify_road(&Road::flat()).unwrap_err().to_string().contains("'flat' road has no profile"));
    let short = iso8608::generate(RoadClass::C, 5.0, 0.05, 1).unwrap();
    assert!(classify_road(&short).unwrap_err().to_string().contains("fewer than the 256"));
}
