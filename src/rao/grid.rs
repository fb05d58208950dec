//! Parameter lists on the command line: `1,2,3.5` or `FROM:TO:STEP` (both ends included when
//! the step lands on TO within round-off).

use crate::io::case::CaseError;

/// Most values a list may expand to (a typo such as `1:6:0.0001` should be an error, not a
/// sixty-thousand-run sweep).
pub const MAX_LIST_VALUES: usize = 1000;

/// A `FROM:TO:STEP` range's end is included if the last step falls within this fraction of a
/// step of it (so `1:2:0.1` ends at 2 despite binary round-off).
const RANGE_END_SLACK: f64 = 1e-9;

/// Parse `spec` for option `field`: a comma-separated list or `FROM:TO:STEP`. Every value must
/// be finite and > 0.
///
/// Errors: [`CaseError::Invalid`] naming `field`, the text and what is allowed.
pub fn parse_list(field: &str, spec: &str) -> Result<Vec<f64>, CaseError> {
    let invalid = |value: &str, allowed: &str| CaseError::Invalid {
        field: field.to_owned(),
        value: value.to_owned(),
        allowed: allowed.to_owned(),
    };
    let number = |s: &str| -> Result<f64, CaseError> {
        let v: f64 = s
            .trim()
            .parse()
            .map_err(|_| invalid(s, "a number, a list 1,2,3 or a range FROM:TO:STEP"))?;
        if v > 0.0 && v.is_finite() {
            Ok(v)
        } else {
            Err(invalid(s, "finite values > 0"))
        }
    };
    let values: Vec<f64> = if spec.contains(':') {
        let parts: Vec<&str> = spec.split(':').collect();
        let [from, to, step] = parts[..] else {
            return Err(invalid(spec, "FROM:TO:STEP with three numbers"));
        };
        let (from, to, step) = (number(from)?, number(to)?, number(step)?);
        if to < from {
            return Err(invalid(spec, "FROM ≤ TO"));
        }
        let count = ((to - from) / step + RANGE_END_SLACK).floor() + 1.0;
        if count > MAX_LIST_VALUES as f64 {
            return Err(invalid(
                spec,
                &format!("at most {MAX_LIST_VALUES} values (raise STEP)"),
            ));
        }
        (0..count as usize)
            .map(|i| from + i as f64 * step)
            .collect()
    } else {
        spec.split(',')
            .map(number)
            .collect::<Result<Vec<f64>, CaseError>>()?
    };
    if values.len() > MAX_LIST_VALUES {
        return Err(invalid(spec, &format!("at most {MAX_LIST_VALUES} values")));
    }
    Ok(values)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Range values are `from + i·step`, one multiplication and one addition: within a few ulps.
    const RANGE_VALUE_TOL: f64 = 1e-12;

    #[test]
    fn lists_and_ranges() {
        assert_eq!(parse_list("x", "1,2, 3.5").unwrap(), vec![1.0, 2.0, 3.5]);
        assert_eq!(parse_list("x", "6").unwrap(), vec![6.0]);
        let r = parse_list("x", "1:2:0.1").unwrap();
        assert_eq!(r.len(), 11, "both ends included");
        assert!((r[10] - 2.0).abs() < RANGE_VALUE_TOL);
        assert_eq!(parse_list("x", "1:6:2").unwrap(), vec![1.0, 3.0, 5.0]);
    }

    #[test]
    fn bad_lists_name_the_field() {
        for bad in [
            "",
            "a",
            "1,,2",
            "-1",
            "0",
            "inf",
            "1:2",
            "2:1:0.5",
            "1:2:0",
            "1:1e6:0.1",
        ] {
            match parse_list("--lambda-over-l", bad) {
                Err(CaseError::Invalid { field, .. }) => assert_eq!(field, "--lambda-over-l"),
                other => panic!("{bad:?} gave {other:?}"),
            }
        }
    }
}
