//! Bracketed scalar root finding: the Illinois variant of regula falsi, falling back to
//! bisection whenever an interpolated point would not shrink the bracket enough. Robust to the
//! small jumps uniform strips put into the force (MODEL.md, "Uniform strips and their
//! artefact"): it converges to the root or to the jump that straddles zero.

/// A bracket `[a, b]` with `f(a)` and `f(b)` of opposite sign, or an exact root.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bracket {
    pub a: f64,
    pub fa: f64,
    pub b: f64,
    pub fb: f64,
}

/// Find x in the bracket with |b − a| ≤ `x_tol`, or f(x) = 0. Returns `None` when the end
/// values do not straddle zero.
pub fn find_root(
    mut f: impl FnMut(f64) -> f64,
    br: Bracket,
    x_tol: f64,
    max_iter: usize,
) -> Option<f64> {
    let Bracket {
        mut a,
        mut fa,
        mut b,
        mut fb,
    } = br;
    if fa == 0.0 {
        return Some(a);
    }
    if fb == 0.0 {
        return Some(b);
    }
    if fa.signum() == fb.signum() || !fa.is_finite() || !fb.is_finite() {
        return None;
    }
    let mut side = 0i8;
    for _ in 0..max_iter {
        if (b - a).abs() <= x_tol {
            break;
        }
        let mut x = (a * fb - b * fa) / (fb - fa);
        let width = (b - a).abs();
        let lo = a.min(b) + 0.05 * width;
        let hi = a.max(b) - 0.05 * width;
        if !x.is_finite() || x < lo || x > hi {
            x = 0.5 * (a + b);
        }
        let fx = f(x);
        if fx == 0.0 {
            return Some(x);
        }
        if fx.signum() == fb.signum() {
            b = x;
            fb = fx;
            if side == -1 {
                fa *= 0.5;
            }
            side = -1;
        } else {
            a = x;
            fa = fx;
            if side == 1 {
                fb *= 0.5;
            }
            side = 1;
        }
    }
    Some(if fa.abs() < fb.abs() { a } else { b })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_a_smooth_root_and_a_jump() {
        let r = find_root(
            |x| x * x - 2.0,
            Bracket {
                a: 0.0,
                fa: -2.0,
                b: 2.0,
                fb: 2.0,
            },
            1e-13,
            200,
        )
        .unwrap();
        assert!((r - 2f64.sqrt()).abs() < 1e-12);
        // A step from −1 to +1 at x = 0.3: the bracket closes on the step.
        let step = |x: f64| if x < 0.3 { -1.0 } else { 1.0 };
        let r = find_root(
            step,
            Bracket {
                a: 0.0,
                fa: -1.0,
                b: 1.0,
                fb: 1.0,
            },
            1e-10,
            200,
        )
        .unwrap();
        assert!((r - 0.3).abs() < 1e-9);
        assert!(
            find_root(
                |x| x,
                Bracket {
                    a: 1.0,
                    fa: 1.0,
                    b: 2.0,
                    fb: 2.0
                },
                1e-9,
                10
            )
            .is_none()
        );
    }
}
