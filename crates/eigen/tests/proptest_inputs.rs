//! Random and hostile inputs never panic; valid ones always solve.

use pipedyn_eigen::{BuildContext, RotationalSpring, boundary_model, solve};
use proptest::prelude::*;

fn hostile() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
        Just(0.0),
        Just(-0.0),
        Just(1.0),
        Just(f64::MIN_POSITIVE / 4.0),
        Just(f64::MAX),
        Just(-1.0),
        Just(1e-300),
        -10.0..10.0f64,
        any::<f64>(),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn spring_constructors_never_panic(r in hostile(), l in hostile(), k in hostile(), ei in hostile(), len in hostile()) {
        let ok_r = RotationalSpring::from_factor(r);
        prop_assert_eq!(ok_r.is_ok(), r.is_finite() && (0.0..=1.0).contains(&r));
        let ok_l = RotationalSpring::from_lambda(l);
        prop_assert_eq!(ok_l.is_ok(), l.is_finite() && l >= 0.0);
        if let Ok(s) = RotationalSpring::from_stiffness(k, ei, len) {
            prop_assert!((0.0..=1.0).contains(&s.factor()));
        }
        // Through the registry, with TOML floats.
        let ctx = BuildContext { ei: Some(ei), length: Some(len) };
        for key in ["r", "lambda", "stiffness"] {
            let t = pipedyn_eigen::Params::new().with(key, r);
            let _ = boundary_model("rotational-spring", &t, &ctx);
        }
    }

    #[test]
    fn valid_springs_always_solve(r1 in 0.0..=1.0f64, r2 in 0.0..=1.0f64, n in 1usize..40) {
        let top = RotationalSpring::from_factor(r1).unwrap();
        let bottom = RotationalSpring::from_factor(r2).unwrap();
        let modes = solve(&top, &bottom, n).unwrap();
        prop_assert_eq!(modes.len(), n);
        for (i, &mu) in modes.mu().iter().enumerate() {
            let lo = (i + 1) as f64 * std::f64::consts::PI;
            prop_assert!(mu >= lo - 1e-9 && mu <= lo + 0.5 * std::f64::consts::PI + 0.02);
        }
    }

    #[test]
    fn any_mode_count_is_handled(n in any::<usize>()) {
        let s = RotationalSpring::from_factor(0.5).unwrap();
        let result = solve(&s, &s, n % 1000);
        prop_assert_eq!(result.is_ok(), (1..=200).contains(&(n % 1000)));
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(150))]

    /// Hostile numbers in every key of `elastic` and in `rows` of `linear`:
    /// an error or a model, never a panic; a model always solves or gives
    /// a typed error.
    #[test]
    fn new_end_models_never_panic(
        a in hostile(), b in hostile(), c in hostile(), d in hostile(),
        ei in hostile(), len in hostile(), key in 0usize..6,
    ) {
        let ctx = BuildContext { ei: Some(ei), length: Some(len) };
        let keys = ["t", "kappa", "translational_stiffness", "r", "lambda", "rotational_stiffness"];
        let t = pipedyn_eigen::Params::new()
            .with(keys[key], a)
            .with(keys[(key + 3) % 6], b);
        if let Ok(end) = boundary_model("elastic", &t, &ctx) {
            let _ = solve(end.as_ref(), end.as_ref(), 5);
        }
        let rows = vec![vec![a, b, c, d], vec![d, c, a, b]];
        let t = pipedyn_eigen::Params::new().with("rows", rows);
        if let Ok(end) = boundary_model("linear", &t, &ctx) {
            let _ = solve(end.as_ref(), &pipedyn_eigen::Clamped, 5);
            let _ = solve(end.as_ref(), end.as_ref(), 5);
        }
    }

    /// Any valid elastic pair solves, with ascending μ ≥ 0, rigid-body modes
    /// only when a corner allows them, and orthonormal modes (checked by
    /// `solve` itself).
    #[test]
    fn valid_elastic_ends_always_solve(
        t1 in 0.0..=1.0f64, r1 in 0.0..=1.0f64, t2 in 0.0..=1.0f64, r2 in 0.0..=1.0f64,
        n in 1usize..25,
    ) {
        let top = pipedyn_eigen::Elastic::from_factors(t1, r1).unwrap();
        let bottom = pipedyn_eigen::Elastic::from_factors(t2, r2).unwrap();
        let modes = solve(&top, &bottom, n).unwrap();
        prop_assert_eq!(modes.len(), n);
        prop_assert!(modes.mu()[0] >= 0.0);
        for w in modes.mu().windows(2) {
            prop_assert!(w[1] > w[0] || (w[0] == 0.0 && w[1] == 0.0), "{:?}", modes.mu());
        }
        if t1 > 1e-9 && t2 > 1e-9 {
            // Two translational springs restrain both rigid-body motions.
            prop_assert_eq!(modes.rigid_body_count(), 0);
        }
    }
}
