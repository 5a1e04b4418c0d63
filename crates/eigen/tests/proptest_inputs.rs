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
            let mut t = toml::Table::new();
            t.insert(key.into(), toml::Value::Float(r));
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
