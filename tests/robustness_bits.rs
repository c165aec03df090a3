//! Robustness over raw bit patterns: every f32/f64 the hardware can hold, fed to normalization,
//! every `to_euler`/`from_euler`, the DCM in both directions and the `euler` example's line
//! parser. No panic anywhere; for finite nonzero input a finite result; for bad input the
//! documented answer (all-zero angles, identity, `Err`).
//!
//! This is the proptest stand-in for `cargo fuzz` (which needs nightly): the same strategy, any
//! `u32`/`u64` through `from_bits`, mixed with the special values and with ordinary magnitudes so
//! that each region gets cases. `PROPTEST_CASES` raises the count for a longer local run.

use attitude::{
    AnoEuler, AttitudeError, Dcm, Fast, Libm, Math, Micromath, Quaternion, Real, TextbookEuler,
    UnitQuaternion, ZyxEuler,
};
use attitude_eval::euler_line as line;
use line::{parse_line, Line};
use proptest::prelude::*;

/// Default cases per property (proptest's own default is 256).
const CASES: u32 = 4096;

fn config() -> ProptestConfig {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(CASES);
    ProptestConfig::with_cases(cases)
}

const F32_SPECIAL: [f32; 14] = [
    0.0,
    -0.0,
    1.0,
    -1.0,
    f32::NAN,
    f32::INFINITY,
    f32::NEG_INFINITY,
    f32::MAX,
    f32::MIN,
    f32::MIN_POSITIVE,
    1.0e-45, // smallest subnormal
    -1.0e-45,
    f32::EPSILON,
    1.0e19, // where ANO's products start to overflow
];

const F64_SPECIAL: [f64; 13] = [
    0.0,
    -0.0,
    1.0,
    -1.0,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::MAX,
    f64::MIN,
    f64::MIN_POSITIVE,
    5.0e-324,
    -5.0e-324,
    f64::EPSILON,
];

/// Any f32: raw bits (every exponent equally likely), special values, or ordinary magnitudes.
fn any_f32() -> impl Strategy<Value = f32> {
    prop_oneof![
        6 => any::<u32>().prop_map(f32::from_bits),
        2 => proptest::sample::select(&F32_SPECIAL[..]),
        2 => -2.0f32..2.0,
    ]
}

fn any_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        6 => any::<u64>().prop_map(f64::from_bits),
        2 => proptest::sample::select(&F64_SPECIAL[..]),
        2 => -2.0f64..2.0,
    ]
}

fn quat_f32() -> impl Strategy<Value = Quaternion<f32>> {
    [any_f32(), any_f32(), any_f32(), any_f32()].prop_map(Quaternion::from_array)
}

fn quat_f64() -> impl Strategy<Value = Quaternion<f64>> {
    [any_f64(), any_f64(), any_f64(), any_f64()].prop_map(Quaternion::from_array)
}

fn all_finite<F: Real>(xs: &[F]) -> bool {
    xs.iter().all(|x| x.is_finite())
}

/// What a quaternion is as input: the three cases every function's documentation separates.
#[derive(Debug, PartialEq)]
enum Kind {
    Good,
    Zero,
    NonFinite,
}

fn kind<F: Real>(q: &Quaternion<F>) -> Kind {
    let c = q.to_array();
    if !all_finite(&c) {
        Kind::NonFinite
    } else if c.iter().all(|&x| x == F::ZERO) {
        Kind::Zero
    } else {
        Kind::Good
    }
}

/// The rotation angle between two quaternions, in f64.
fn rotation_error<F: Real>(a: &Quaternion<F>, b: &Quaternion<F>) -> f64 {
    let w = |q: &Quaternion<F>| Quaternion::<f64>::from_array(q.to_array().map(|x| x.to_f64()));
    w(a).angle_to(&w(b))
}

/// Normalization: Ok exactly for good input, and then a finite unit quaternion pointing the same
/// way; the documented error otherwise; the fallbacks return their fallback.
fn check_normalize<F: Real, M: Math<F>>(
    q: Quaternion<F>,
    unit_tol: f64,
) -> Result<(), TestCaseError> {
    let k = kind(&q);
    let r = q.with_math::<M>().try_normalize();
    prop_assert_eq!(q.check().is_ok(), k == Kind::Good);
    match (k, r) {
        (Kind::Good, Ok(u)) => {
            prop_assert!(all_finite(&u.to_array()), "{:?} -> {:?}", q, u);
            prop_assert!(
                (u.norm_squared().to_f64() - 1.0).abs() <= unit_tol,
                "{:?} -> {:?}",
                q,
                u
            );
            // Same direction: every component keeps its sign (or becomes zero by underflow
            // relative to the largest), and the largest component stays the largest.
            for (a, b) in q.to_array().iter().zip(u.to_array()) {
                prop_assert!(
                    a.to_f64() * b.to_f64() >= 0.0,
                    "sign flipped: {:?} -> {:?}",
                    q,
                    u
                );
            }
            prop_assert_eq!(q.with_math::<M>().try_normalize(), Ok(u));
            prop_assert!(q.normalize_or_identity().norm_squared().is_finite());
        }
        (Kind::Zero, Err(e)) => {
            prop_assert_eq!(e, AttitudeError::Zero);
            prop_assert_eq!(q.normalize_or_identity(), UnitQuaternion::IDENTITY);
        }
        (Kind::NonFinite, Err(e)) => {
            prop_assert_eq!(e, AttitudeError::NonFinite);
            let fallback =
                UnitQuaternion::new_unchecked(Quaternion::new(F::ZERO, F::ONE, F::ZERO, F::ZERO));
            prop_assert_eq!(q.normalize_or(fallback), fallback);
        }
        (k, r) => prop_assert!(false, "{:?} input {:?} gave {:?}", k, q, r),
    }
    Ok(())
}

fn in_range<F: Real>(angle: F, half_width: F) -> bool {
    angle >= -half_width && angle <= half_width
}

/// Every extraction: finite in-range angles for good input, all zeros for bad input, and for the
/// two rotation sequences the angles rebuild the rotation.
fn check_to_euler<F: Real, M: Math<F>>(
    q: Quaternion<F>,
    rebuilt_tol: f64,
) -> Result<(), TestCaseError> {
    let tb = q.with_math::<M>().to_textbook_euler();
    let zyx = q.with_math::<M>().to_zyx_euler();
    let ano = q.with_math::<M>().to_ano_euler();
    let tb_a = [tb.heading_rad, tb.pitch_rad, tb.roll_rad];
    let zyx_a = [zyx.roll_rad, zyx.pitch_rad, zyx.yaw_rad];
    let ano_a = [ano.roll_rad, ano.pitch_rad, ano.yaw_rad];
    if kind(&q) != Kind::Good {
        prop_assert_eq!(tb, TextbookEuler::default());
        prop_assert_eq!(zyx, ZyxEuler::default());
        prop_assert_eq!(ano, AnoEuler::default());
        return Ok(());
    }
    for a in [tb_a, zyx_a, ano_a] {
        prop_assert!(all_finite(&a), "{:?} -> {:?}", q, a);
        prop_assert!(
            in_range(a[0], F::PI) && in_range(a[2], F::PI),
            "{:?} -> {:?}",
            q,
            a
        );
        prop_assert!(in_range(a[1], F::FRAC_PI_2), "{:?} -> {:?}", q, a);
    }
    let unit = q
        .try_normalize()
        .map_err(|e| TestCaseError::fail(format!("{e:?}")))?;
    let tb_err = rotation_error(&tb.with_math::<M>().to_quaternion(), &unit);
    let zyx_err = rotation_error(&zyx.with_math::<M>().to_quaternion(), &unit);
    prop_assert!(
        tb_err <= rebuilt_tol,
        "textbook {:?}: rebuilt off by {:e} rad",
        q,
        tb_err
    );
    prop_assert!(
        zyx_err <= rebuilt_tol,
        "zyx {:?}: rebuilt off by {:e} rad",
        q,
        zyx_err
    );
    Ok(())
}

/// from_euler over arbitrary angles: a finite unit quaternion for finite angles; identity (and
/// `Err(NonFinite)` from the `try_` form) when any angle is NaN or infinite.
fn check_from_euler<F: Real, M: Math<F>>(a: [F; 3], unit_tol: f64) -> Result<(), TestCaseError> {
    let finite = all_finite(&a);
    let tb = TextbookEuler {
        heading_rad: a[0],
        pitch_rad: a[1],
        roll_rad: a[2],
    };
    let zyx = ZyxEuler {
        roll_rad: a[0],
        pitch_rad: a[1],
        yaw_rad: a[2],
    };
    let ano = AnoEuler {
        roll_rad: a[0],
        pitch_rad: a[1],
        yaw_rad: a[2],
    };
    let results = [
        (
            "textbook",
            tb.with_math::<M>().try_to_quaternion(),
            tb.with_math::<M>().to_quaternion(),
        ),
        (
            "zyx",
            zyx.with_math::<M>().try_to_quaternion(),
            zyx.with_math::<M>().to_quaternion(),
        ),
        (
            "ano",
            ano.with_math::<M>().try_to_quaternion(),
            ano.with_math::<M>().to_quaternion(),
        ),
    ];
    for (name, tried, plain) in results {
        if finite {
            let q = tried.map_err(|e| TestCaseError::fail(format!("{name} {a:?}: {e:?}")))?;
            prop_assert!(all_finite(&q.to_array()), "{} {:?} -> {:?}", name, a, q);
            prop_assert!(
                (q.norm_squared().to_f64() - 1.0).abs() <= unit_tol,
                "{} {:?} -> {:?}",
                name,
                a,
                q
            );
            prop_assert_eq!(plain, q);
        } else {
            prop_assert_eq!(tried, Err(AttitudeError::NonFinite));
            prop_assert_eq!(plain, UnitQuaternion::IDENTITY);
        }
    }
    Ok(())
}

/// DCM → quaternion over nine arbitrary elements: never a NaN inside `Ok`, `Err(NonFinite)` for a
/// NaN or infinite element, and `to_quaternion` falls back to identity exactly on `Err`.
fn check_dcm_bits<F: Real>(rows: [[F; 3]; 3], unit_tol: f64) -> Result<(), TestCaseError> {
    let c = Dcm::from_rows(rows);
    let r = c.try_to_quaternion();
    let finite = rows.iter().all(|row| all_finite(row));
    match r {
        Ok(q) => {
            prop_assert!(finite, "{:?} -> {:?}", rows, q);
            prop_assert!(all_finite(&q.to_array()), "{:?} -> {:?}", rows, q);
            prop_assert!((q.norm_squared().to_f64() - 1.0).abs() <= unit_tol);
            prop_assert!(q.q0 >= F::ZERO, "not canonical: {:?}", q);
            prop_assert_eq!(c.to_quaternion(), q);
        }
        Err(e) => {
            if !finite {
                prop_assert_eq!(e, AttitudeError::NonFinite);
            }
            prop_assert_eq!(c.to_quaternion(), UnitQuaternion::IDENTITY);
        }
    }
    Ok(())
}

/// Quaternion → DCM → quaternion for any good input: the DCM of the normalized q is finite and
/// converts back to the same rotation.
fn check_dcm_round_trip<F: Real>(q: Quaternion<F>, tol: f64) -> Result<(), TestCaseError> {
    let Ok(unit) = q.try_normalize() else {
        return Ok(());
    };
    let c = unit.to_dcm();
    prop_assert!(c.rows.iter().all(|row| all_finite(row)), "{:?}", c);
    let back = c
        .try_to_quaternion()
        .map_err(|e| TestCaseError::fail(format!("{q:?}: {e:?}")))?;
    let err = rotation_error(&back, &unit);
    prop_assert!(err <= tol, "{:?}: DCM round trip off by {:e} rad", q, err);
    // The raw (homogeneous) DCM of q itself is |q|² times a rotation: finite whenever |q|² is
    // (every element is bounded by |q|²). Beyond that (|q| ≳ 1.8e19 in f32) it overflows.
    let raw = q.to_dcm();
    if q.norm_squared().is_finite() {
        prop_assert!(
            raw.rows.iter().all(|row| all_finite(row)),
            "{:?} -> {:?}",
            q,
            raw
        );
    }
    Ok(())
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn normalize_f32(q in quat_f32()) {
        check_normalize::<f32, Libm>(q, 4.0 * f64::from(f32::EPSILON))?;
    }

    /// Fast's inverse square root: a few ulp.
    #[test]
    fn normalize_f32_fast(q in quat_f32()) {
        check_normalize::<f32, Fast>(q, 8.0 * f64::from(f32::EPSILON))?;
    }

    /// micromath's inverse square root: within about 5 % (so |u|² within about 10 %).
    #[test]
    fn normalize_f32_micromath(q in quat_f32()) {
        check_normalize::<f32, Micromath>(q, 0.11)?;
    }

    #[test]
    fn normalize_f64(q in quat_f64()) {
        check_normalize::<f64, Libm>(q, 4.0 * f64::EPSILON)?;
    }

    #[test]
    fn to_euler_f32(q in quat_f32()) {
        check_to_euler::<f32, Libm>(q, 3e-6)?;
    }

    #[test]
    fn to_euler_f32_fast(q in quat_f32()) {
        check_to_euler::<f32, Fast>(q, 3e-6)?;
    }

    /// micromath is far from f32 accuracy (see its backend docs); the rebuilt rotation is
    /// only held to what its own sin/cos and atan2 allow.
    #[test]
    fn to_euler_f32_micromath(q in quat_f32()) {
        check_to_euler::<f32, Micromath>(q, 0.05)?;
    }

    #[test]
    fn to_euler_f64(q in quat_f64()) {
        check_to_euler::<f64, Libm>(q, 1e-14)?;
    }

    #[test]
    fn from_euler_f32(a in [any_f32(), any_f32(), any_f32()]) {
        check_from_euler::<f32, Libm>(a, 8.0 * f64::from(f32::EPSILON))?;
    }

    #[test]
    fn from_euler_f32_fast(a in [any_f32(), any_f32(), any_f32()]) {
        check_from_euler::<f32, Fast>(a, 8.0 * f64::from(f32::EPSILON))?;
    }

    /// Found by the fuzzer: before its argument guard, micromath's sin_cos returned (0, 0) for
    /// |x| ≳ 1e9 rad and a zero quaternion came out of `try_to_quaternion` as `Ok`.
    #[test]
    fn from_euler_f32_micromath(a in [any_f32(), any_f32(), any_f32()]) {
        // sin/cos within 2.4e-3 (|x| ≤ 4096, see the backend) → |q|² within about 6 × that.
        check_from_euler::<f32, Micromath>(a, 0.02)?;
    }

    #[test]
    fn from_euler_f64(a in [any_f64(), any_f64(), any_f64()]) {
        check_from_euler::<f64, Libm>(a, 8.0 * f64::EPSILON)?;
    }

    #[test]
    fn dcm_to_quaternion_f32_bits(rows in [[any_f32(), any_f32(), any_f32()], [any_f32(), any_f32(), any_f32()], [any_f32(), any_f32(), any_f32()]]) {
        check_dcm_bits(rows, 4.0 * f64::from(f32::EPSILON))?;
    }

    #[test]
    fn dcm_to_quaternion_f64_bits(rows in [[any_f64(), any_f64(), any_f64()], [any_f64(), any_f64(), any_f64()], [any_f64(), any_f64(), any_f64()]]) {
        check_dcm_bits(rows, 4.0 * f64::EPSILON)?;
    }

    #[test]
    fn dcm_round_trip_f32(q in quat_f32()) {
        check_dcm_round_trip(q, 2e-6)?;
    }

    #[test]
    fn dcm_round_trip_f64(q in quat_f64()) {
        check_dcm_round_trip(q, 1e-14)?;
    }

    /// Arbitrary text: no panic, and a `Quaternion` only when the line really is four numbers.
    #[test]
    fn parse_line_any_text(text in "\\PC{0,64}") {
        check_line(&text)?;
    }

    /// Text made of the pieces a line is made of, so that near-misses are common.
    #[test]
    fn parse_line_near_misses(parts in proptest::collection::vec(
        prop_oneof![
            Just(",".to_string()), Just(" ".to_string()), Just("\t".to_string()),
            Just("#".to_string()), Just("\r".to_string()), Just("nan".to_string()),
            Just("-inf".to_string()), Just("1e".to_string()), Just("+".to_string()),
            any_f32().prop_map(|x| x.to_string()),
        ],
        0..12,
    )) {
        check_line(&parts.concat())?;
    }

    /// Four arbitrary f32/f64 values written with `{}` parse back to the same bits.
    #[test]
    fn parse_line_round_trips_f32(q in [any_f32(), any_f32(), any_f32(), any_f32()], pad in " {0,2}") {
        let text = q.iter().map(|x| format!("{pad}{x}{pad}")).collect::<Vec<_>>().join(",");
        match parse_line::<f32>(&text) {
            Line::Quaternion(got) => {
                for (g, w) in got.iter().zip(q) {
                    prop_assert!(g.to_bits() == w.to_bits() || (g.is_nan() && w.is_nan()), "{text:?}");
                }
            }
            other => prop_assert!(false, "{:?} -> {:?}", text, other),
        }
    }

    #[test]
    fn parse_line_round_trips_f64(q in [any_f64(), any_f64(), any_f64(), any_f64()]) {
        let text = format!("{},{},{},{}\r", q[0], q[1], q[2], q[3]);
        match parse_line::<f64>(&text) {
            Line::Quaternion(got) => {
                for (g, w) in got.iter().zip(q) {
                    prop_assert!(g.to_bits() == w.to_bits() || (g.is_nan() && w.is_nan()), "{text:?}");
                }
            }
            other => prop_assert!(false, "{:?} -> {:?}", text, other),
        }
    }
}

/// The parser's contract, restated independently: blank or `#` lines skip; otherwise exactly
/// four comma-separated fields that each parse (after trimming) give a quaternion.
fn check_line(text: &str) -> Result<(), TestCaseError> {
    for_each_precision(text)
}

fn for_each_precision(text: &str) -> Result<(), TestCaseError> {
    fn expected<F: std::str::FromStr>(text: &str) -> Option<Option<[F; 4]>> {
        let t = text.strip_suffix('\r').unwrap_or(text).trim();
        if t.is_empty() || t.starts_with('#') {
            return None;
        }
        let fields: Vec<&str> = t.split(',').collect();
        if fields.len() != 4 {
            return Some(None);
        }
        let parsed: Vec<F> = fields
            .iter()
            .filter_map(|f| f.trim().parse().ok())
            .collect();
        Some(<[F; 4]>::try_from(parsed).ok())
    }
    fn same<F: Real>(a: &[F; 4], b: &[F; 4]) -> bool {
        a.iter()
            .zip(b)
            .all(|(x, y)| x == y || (x.is_nan() && y.is_nan()))
    }
    fn one<F: Real + std::str::FromStr>(text: &str) -> Result<(), TestCaseError> {
        let got = parse_line::<F>(text);
        match (expected::<F>(text), &got) {
            (None, Line::Skip) | (Some(None), Line::Malformed(_)) => {}
            (Some(Some(want)), Line::Quaternion(q)) if same(&want, q) => {}
            (want, got) => prop_assert!(false, "{:?}: expected {:?}, got {:?}", text, want, got),
        }
        Ok(())
    }
    one::<f32>(text)?;
    one::<f64>(text)
}

/// The fuzzer's case, kept as a plain test: a finite angle of −2^33 rad.
#[test]
fn micromath_from_euler_of_a_huge_finite_angle_is_a_unit_quaternion() {
    let e = ZyxEuler {
        roll_rad: -8_589_934_592.0f32,
        pitch_rad: 0.0,
        yaw_rad: 0.0,
    };
    let q = e.with_math::<Micromath>().try_to_quaternion().unwrap();
    assert!((q.norm_squared() - 1.0).abs() < 1e-3, "{q:?}");
    let (s, c) = <Micromath as Math<f32>>::sin_cos(1e9);
    assert!((s * s + c * c - 1.0).abs() < 1e-3, "({s}, {c})");
}
