//! The baseline and the wide (AVX2 + FMA) kernels: the same steps on the same inputs in one
//! process differ only by rounding, and REF_TIRE_KERNEL=baseline selects the baseline kernel.

use ref_ring::{
    ContactDeformation, Influence, Inputs, KERNEL_VARIABLE, KernelVariant, PointLoad, PropagatorKind, RingTire,
    TireError, TireParameters, kernel_selection, kernel_variant,
};

fn outputs(t: &RingTire) -> Vec<f64> {
    let (a, c) = (t.axle_load(), t.contact_deformation());
    let angles = [-0.3, 0.0, 0.1, 2.0];
    let mut at = [ContactDeformation::default(); 4];
    t.deformation_at(&angles, &mut at);
    let mut profile = [0.0; 9];
    t.radial_profile(&[0.0, 0.4, 0.8, 1.2, 1.6, 2.0, 2.4, 2.8, 3.2], &mut profile);
    let mut all = vec![a.fx, a.fz, a.my, c.w, c.v, c.dw];
    all.extend(at.iter().flat_map(|d| [d.w, d.v, d.dw]));
    all.extend(profile);
    all
}

#[test]
fn the_variants_differ_only_by_rounding() {
    if !KernelVariant::Wide.is_available() {
        eprintln!("this CPU lacks AVX2 or FMA: only the baseline kernel runs");
        let mut t = RingTire::new(TireParameters::default(), PropagatorKind::FullDamping).unwrap();
        assert_eq!(t.set_kernel_variant(KernelVariant::Wide), Err(TireError::KernelUnavailable(KernelVariant::Wide)));
        return;
    }
    // 2000 steps (the paper's 0.2 s) with changing, ramped inputs and point loads, at N = 30 and
    // 200. A fused multiply-add rounds once where the baseline rounds twice; over a run the two
    // drift apart like any two roundings of the same steps (docs/model.md: 1000 steps against one
    // agree to 4.8e-13). Bound: 2e-12 of each output's largest size over the run; measured
    // 1.2e-14 (printed).
    for (modes, kind) in
        [(30, PropagatorKind::Perturbation), (30, PropagatorKind::FullDamping), (200, PropagatorKind::FullDamping)]
    {
        let params = TireParameters { modes, ..Default::default() };
        let mut baseline = RingTire::new(params, kind).unwrap();
        baseline.set_kernel_variant(KernelVariant::Baseline).unwrap();
        let mut wide = baseline.clone();
        wide.set_kernel_variant(KernelVariant::Wide).unwrap();
        assert_eq!((baseline.kernel_variant(), wide.kernel_variant()), (KernelVariant::Baseline, KernelVariant::Wide));
        let (mut largest, mut worst) = (vec![0.0f64; 28], vec![0.0f64; 28]);
        let mut identical = true;
        for k in 0..2000 {
            let x = k as f64;
            let inputs = Inputs {
                omega: 200.0,
                contact_fz: 1e4 + 2e3 * (0.01 * x).sin(),
                contact_fx: 500.0 * (0.003 * x).cos(),
                hub_ax: 0.0,
                hub_az: -2.0,
            };
            let rates = Inputs { contact_fz: if k % 3 == 0 { 1e5 } else { 0.0 }, ..Default::default() };
            let points = [PointLoad::held(0.08, 2e3 + x, 50.0).ramped(1e4, 0.0), PointLoad::held(-0.08, 1.5e3, -30.0)];
            for t in [&mut baseline, &mut wide] {
                t.set_inputs(inputs).unwrap();
                t.set_input_rates(rates).unwrap();
                t.set_point_loads(&points).unwrap();
                t.step(1e-4).unwrap();
            }
            let (b, w) = (outputs(&baseline), outputs(&wide));
            identical &= b == w;
            for i in 0..b.len() {
                largest[i] = largest[i].max(b[i].abs());
                worst[i] = worst[i].max((b[i] - w[i]).abs());
            }
        }
        let relative = (0..28).map(|i| worst[i] / largest[i]).fold(0.0, f64::max);
        eprintln!("N = {modes} {kind:?}: wide vs baseline, largest relative difference {relative:.2e}");
        assert!(relative <= 2e-12, "N = {modes} {kind:?}: {relative:e}");
        // The fused multiply-adds are really used (else the test compares a variant with itself).
        assert!(!identical, "N = {modes} {kind:?}: the wide kernel rounded exactly as the baseline");
    }
}

#[test]
fn the_influence_matrices_of_the_variants_differ_only_by_rounding() {
    if !KernelVariant::Wide.is_available() {
        return;
    }
    // The road contact's K x K influence of end-of-step w and dw per unit point load, K = 9 over
    // a contact patch, at N = 30 and 200. Both variants do the same Horner sums; the wide one is
    // compiled for x86-64-v3 (Rust does not contract a * b + c into an FMA by itself, so the
    // difference may be zero). Bound: 1e-12 of each matrix's largest entry (the rounding of N
    // terms, some N eps).
    let angles: Vec<f64> = (0..9).map(|j| -0.2 + 0.05 * j as f64).collect();
    for modes in [30, 200] {
        let params = TireParameters { modes, ..Default::default() };
        let mut baseline = RingTire::new(params, PropagatorKind::FullDamping).unwrap();
        baseline.set_inputs(Inputs { omega: 150.0, contact_fz: 5e3, ..Default::default() }).unwrap();
        baseline.set_kernel_variant(KernelVariant::Baseline).unwrap();
        let mut wide = baseline.clone();
        wide.set_kernel_variant(KernelVariant::Wide).unwrap();
        let (mut b, mut w) = (Influence::default(), Influence::default());
        baseline.influence(1e-4, &angles, &mut b).unwrap();
        wide.influence(1e-4, &angles, &mut w).unwrap();
        let parts = |i: &Influence| {
            [
                i.radial_hold(),
                i.radial_ramp(),
                i.tangential_hold(),
                i.tangential_ramp(),
                i.radial_hold_rate(),
                i.tangential_hold_rate(),
            ]
            .map(<[f64]>::to_vec)
        };
        for (k, (x, y)) in parts(&b).iter().zip(parts(&w)).enumerate() {
            let largest = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            assert!(largest > 0.0, "N = {modes}, part {k}: all zero");
            let worst = x.iter().zip(&y).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
            assert!(worst <= 1e-12 * largest, "N = {modes}, part {k}: {worst:e} of {largest:e}");
        }
    }
}

#[test]
fn the_process_takes_the_wide_kernel_where_the_cpu_has_it_unless_told_otherwise() {
    let selection = kernel_selection();
    let setting = std::env::var(KERNEL_VARIABLE).ok();
    let expected = match setting.as_deref().map(str::trim) {
        Some(s) if s.eq_ignore_ascii_case("baseline") => KernelVariant::Baseline,
        None | Some("") | Some("auto") | Some("wide") if KernelVariant::Wide.is_available() => KernelVariant::Wide,
        _ => KernelVariant::Baseline,
    };
    assert_eq!(selection.variant, expected, "{}", selection.reason);
    assert_eq!(kernel_variant(), expected);
    let tire = RingTire::new(TireParameters::default(), PropagatorKind::FullDamping).unwrap();
    assert_eq!(tire.kernel_variant(), expected);
}

#[test]
fn the_variable_forces_the_baseline_kernel_in_a_child_process() {
    // The variable is read once per process: run this test binary again with it set.
    if std::env::var_os("REF_TIRE_KERNEL_CHILD").is_some() {
        return;
    }
    let me = std::env::current_exe().unwrap();
    let status = std::process::Command::new(me)
        .args(["--exact", "the_process_takes_the_wide_kernel_where_the_cpu_has_it_unless_told_otherwise", "--quiet"])
        .env(KERNEL_VARIABLE, "baseline")
        .env("REF_TIRE_KERNEL_CHILD", "1")
        .output()
        .unwrap();
    assert!(status.status.success(), "{}", String::from_utf8_lossy(&status.stdout));
    let out = String::from_utf8_lossy(&status.stdout);
    assert!(out.contains("1 passed"), "{out}");
}
