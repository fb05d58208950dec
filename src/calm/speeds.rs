//! Speed ranges `FROM:TO:STEP` for calm-water sweeps, and the warning for speeds below the
//! planing range.
//!
//! A range lists `FROM, FROM + STEP, …` up to and including `TO` when `TO − FROM` is a whole
//! number of steps (to [`WHOLE_STEP_TOL`] of a step), each value computed as `FROM + i·STEP` so
//! round-off does not accumulate. Values are in the unit the caller names ([`SpeedUnit`]).

use crate::units;
use serde::{Deserialize, Serialize};

/// Fraction of a step by which `TO` may fall short of the last whole step and still be
/// included: absorbs the round-off of decimal steps such as 0.1 (far below any meaningful step).
pub const WHOLE_STEP_TOL: f64 = 1e-9;
/// Most speeds one range may list: a sweep beyond that is almost surely a typing slip.
pub const MAX_SPEEDS: usize = 1000;
/// Fridsma's speed–length ratio V/√L below which the hull is not yet planing (MODEL.md: the
/// model omits wave-making resistance, so it is not valid in the displacement range,
/// V/√L ≈ 2, and the transition to it). Below this a sweep warns.
pub const PLANING_MIN_V_OVER_SQRT_L: f64 = 3.0;

/// The unit of a speed range.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SpeedUnit {
    /// Fridsma's speed–length ratio V/√L, V in knots and L in feet.
    VOverSqrtL,
    /// Metres per second.
    MetresPerSecond,
}

/// A parsed speed range.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SpeedRange {
    pub from: f64,
    pub to: f64,
    pub step: f64,
    pub unit: SpeedUnit,
}

/// Why a speed range was rejected. Each message reads as the allowed form followed by what was
/// wrong, so it can follow "allowed" in a [`crate::io::case::CaseError::Invalid`].
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SpeedRangeError {
    #[error(
        "three numbers FROM:TO:STEP separated by ':', e.g. 4:6:0.5 (got {parts} part{})",
        if *parts == 1 { "" } else { "s" }
    )]
    Form { parts: usize },
    #[error("FROM:TO:STEP of numbers, e.g. 4:6:0.5 ({part} \"{text}\" is not a number)")]
    NotANumber { part: &'static str, text: String },
    #[error("FROM:TO:STEP with FROM, TO and STEP finite and > 0 ({part} is {value})")]
    NotPositive { part: &'static str, value: f64 },
    #[error("FROM:TO:STEP with FROM ≤ TO (FROM {from} > TO {to}: the range is empty)")]
    Inverted { from: f64, to: f64 },
    #[error("a range of at most {max} speeds ({from}:{to}:{step} gives {count})")]
    TooMany {
        from: f64,
        to: f64,
        step: f64,
        count: usize,
        max: usize,
    },
}

impl SpeedRange {
    /// Parse `FROM:TO:STEP` (surrounding spaces allowed) in `unit`.
    pub fn parse(text: &str, unit: SpeedUnit) -> Result<Self, SpeedRangeError> {
        let parts: Vec<&str> = text.split(':').map(str::trim).collect();
        if parts.len() != 3 {
            return Err(SpeedRangeError::Form { parts: parts.len() });
        }
        let mut v = [0.0; 3];
        for (i, name) in ["FROM", "TO", "STEP"].into_iter().enumerate() {
            let x: f64 = parts[i].parse().map_err(|_| SpeedRangeError::NotANumber {
                part: name,
                text: parts[i].to_owned(),
            })?;
            if !(x.is_finite() && x > 0.0) {
                return Err(SpeedRangeError::NotPositive {
                    part: name,
                    value: x,
                });
            }
            v[i] = x;
        }
        let [from, to, step] = v;
        if from > to {
            return Err(SpeedRangeError::Inverted { from, to });
        }
        let range = Self {
            from,
            to,
            step,
            unit,
        };
        let count = range.count_unchecked();
        if count > MAX_SPEEDS {
            return Err(SpeedRangeError::TooMany {
                from,
                to,
                step,
                count,
                max: MAX_SPEEDS,
            });
        }
        Ok(range)
    }

    /// Number of values, `floor((TO − FROM)/STEP + tol) + 1`, saturating for huge ratios.
    fn count_unchecked(&self) -> usize {
        let n = ((self.to - self.from) / self.step + WHOLE_STEP_TOL).floor();
        if n >= (usize::MAX / 2) as f64 {
            usize::MAX
        } else {
            n as usize + 1
        }
    }

    /// The values, in the range's unit, ascending.
    pub fn values(&self) -> Vec<f64> {
        (0..self.count_unchecked())
            .map(|i| (self.from + i as f64 * self.step).min(self.to))
            .collect()
    }

    /// The values as speeds in m/s on a hull of keel length `length_m`.
    pub fn speeds_m_s(&self, length_m: f64) -> Vec<f64> {
        self.values()
            .into_iter()
            .map(|v| match self.unit {
                SpeedUnit::VOverSqrtL => units::speed_from_v_over_sqrt_l(v, length_m),
                SpeedUnit::MetresPerSecond => v,
            })
            .collect()
    }
}

/// A warning with numbers for the speeds (m/s) of a sweep on a hull of length `length_m` and
/// beam `beam_m` that lie below [`PLANING_MIN_V_OVER_SQRT_L`]; `None` when all are planing.
pub fn below_planing_warning(
    speeds_m_s: &[f64],
    length_m: f64,
    beam_m: f64,
    gravity_m_s2: f64,
) -> Option<String> {
    let low: Vec<String> = speeds_m_s
        .iter()
        .map(|&u| (u, units::v_over_sqrt_l_from_speed(u, length_m)))
        .filter(|&(_, r)| r < PLANING_MIN_V_OVER_SQRT_L * (1.0 - WHOLE_STEP_TOL))
        .map(|(u, r)| {
            format!(
                "V/√L {r:.2} ({u:.3} m/s, C_v {:.2})",
                units::beam_froude(u, beam_m, gravity_m_s2)
            )
        })
        .collect();
    (!low.is_empty()).then(|| {
        format!(
            "{} speed{} below the planing range (V/√L < {PLANING_MIN_V_OVER_SQRT_L}, i.e. below {:.3} m/s on this {length_m} m hull): {}. The model omits wave-making resistance, so in the displacement and transition range its trim, rise and R_T/Δ are not valid.",
            low.len(),
            if low.len() == 1 { "" } else { "s" },
            units::speed_from_v_over_sqrt_l(PLANING_MIN_V_OVER_SQRT_L, length_m),
            low.join(", ")
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Range values are `FROM + i·STEP`: a couple of ulps of the largest value.
    const VALUE_TOL: f64 = 1e-12;

    #[test]
    fn ranges_include_to_when_it_is_a_whole_number_of_steps() {
        let r = SpeedRange::parse("4:6:0.5", SpeedUnit::VOverSqrtL).unwrap();
        let v = r.values();
        assert_eq!(v.len(), 5);
        for (got, want) in v.iter().zip([4.0, 4.5, 5.0, 5.5, 6.0]) {
            assert!((got - want).abs() < VALUE_TOL, "{v:?}");
        }
        // 0.1 is not exact in binary: 3 + 30 × 0.1 must still give 31 values ending at 6.
        let v = SpeedRange::parse(" 3 : 6 : 0.1 ", SpeedUnit::VOverSqrtL)
            .unwrap()
            .values();
        assert_eq!(v.len(), 31);
        assert!((v[30] - 6.0).abs() < VALUE_TOL);
        // TO not on a step: the last value is the last whole step below it.
        let v = SpeedRange::parse("4:5.9:0.5", SpeedUnit::MetresPerSecond)
            .unwrap()
            .values();
        assert_eq!(v, vec![4.0, 4.5, 5.0, 5.5]);
        // FROM = TO: one speed.
        let v = SpeedRange::parse("5:5:1", SpeedUnit::VOverSqrtL)
            .unwrap()
            .values();
        assert_eq!(v, vec![5.0]);
    }

    #[test]
    fn v_over_sqrt_l_converts_on_the_hull_length() {
        // V/√L 6 on L = 1.143 m: 6 × √(1.143/0.3048) kn = 11.619 kn = 5.977 m/s.
        let r = SpeedRange::parse("6:6:1", SpeedUnit::VOverSqrtL).unwrap();
        let u = r.speeds_m_s(1.143)[0];
        let want = 6.0 * (1.143f64 / 0.3048).sqrt() * 1852.0 / 3600.0;
        assert!((u - want).abs() < VALUE_TOL, "{u}");
    }

    #[test]
    fn bad_ranges_name_the_part_and_the_allowed_form() {
        let e = |t: &str| SpeedRange::parse(t, SpeedUnit::VOverSqrtL).unwrap_err();
        assert_eq!(e("4:6"), SpeedRangeError::Form { parts: 2 });
        assert!(e("4-6").to_string().contains("FROM:TO:STEP"));
        assert!(matches!(
            e("4:x:1"),
            SpeedRangeError::NotANumber { part: "TO", .. }
        ));
        assert!(matches!(
            e("0:6:1"),
            SpeedRangeError::NotPositive {
                part: "FROM",
                value: 0.0
            }
        ));
        assert!(matches!(
            e("4:6:-0.5"),
            SpeedRangeError::NotPositive { part: "STEP", .. }
        ));
        assert!(matches!(e("4:6:nan"), SpeedRangeError::NotPositive { .. }));
        let inv = e("6:4:0.5");
        assert_eq!(inv, SpeedRangeError::Inverted { from: 6.0, to: 4.0 });
        assert!(inv.to_string().contains("FROM 6 > TO 4"), "{inv}");
        assert!(matches!(
            e("1:100:0.01"),
            SpeedRangeError::TooMany { count: 9901, .. }
        ));
    }

    #[test]
    fn warning_lists_only_speeds_below_the_planing_range() {
        let l = 1.15;
        let u = |r: f64| units::speed_from_v_over_sqrt_l(r, l);
        assert_eq!(
            below_planing_warning(&[u(3.0), u(6.0)], l, 0.23, 9.80665),
            None
        );
        let w = below_planing_warning(&[u(2.0), u(2.5), u(4.0)], l, 0.23, 9.80665).unwrap();
        assert!(w.starts_with("2 speeds below"), "{w}");
        assert!(w.contains("V/√L 2.00") && w.contains("V/√L 2.50"), "{w}");
        assert!(!w.contains("V/√L 4.00"), "{w}");
    }
}
