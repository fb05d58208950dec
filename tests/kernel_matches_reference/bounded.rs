//! A number that carries, beside its value, a first-order bound on its round-off: a running
//! forward-error analysis (Wilkinson 1963; Higham 2002, §3.3). Each operation adds its own
//! rounding, ε |result|, to the inputs' errors carried through its derivatives, so evaluating a
//! formula on `Bounded` gives its value `v` and `m` with |round-off| ≲ ε m. Where a sum cancels,
//! `m` keeps the size of its terms, so a result is judged against what it was computed from,
//! not against its (possibly tiny) value; where nothing cancels, m ≈ a few × |v|.

use std::ops::{Add, Div, Mul, Neg, Sub};

#[derive(Clone, Copy, Debug)]
pub struct Bounded {
    /// The value.
    pub v: f64,
    /// The error bound in units of ε (≥ |v|).
    pub m: f64,
}

/// An input known exactly (a state component, a model constant).
pub fn exact(v: f64) -> Bounded {
    Bounded { v, m: v.abs() }
}

impl Bounded {
    /// sin and cos: `δ sin φ = cos φ δφ`, `δ cos φ = −sin φ δφ`.
    pub fn sin_cos(self) -> (Bounded, Bounded) {
        let (s, c) = self.v.sin_cos();
        (
            Bounded {
                v: s,
                m: s.abs() + c.abs() * self.m,
            },
            Bounded {
                v: c,
                m: c.abs() + s.abs() * self.m,
            },
        )
    }

    /// tanh: `δ tanh x = (1 − tanh² x) δx`.
    pub fn tanh(self) -> Bounded {
        let t = self.v.tanh();
        Bounded {
            v: t,
            m: t.abs() + (1.0 - t * t) * self.m,
        }
    }

    /// exp: `δe^x = e^x δx`.
    pub fn exp(self) -> Bounded {
        let e = self.v.exp();
        Bounded {
            v: e,
            m: e * (1.0 + self.m),
        }
    }

    /// √x: `δ√x = δx / (2√x)`.
    pub fn sqrt(self) -> Bounded {
        let s = self.v.sqrt();
        Bounded {
            v: s,
            m: s + self.m / (2.0 * s),
        }
    }

    /// log10 x: `δ log10 x = δx / (x ln 10)`.
    pub fn log10(self) -> Bounded {
        let l = self.v.log10();
        Bounded {
            v: l,
            m: l.abs() + self.m / (self.v.abs() * std::f64::consts::LN_10),
        }
    }

    pub fn abs(self) -> Bounded {
        Bounded {
            v: self.v.abs(),
            m: self.m,
        }
    }

    /// max(x, floor) with an exact floor.
    pub fn max(self, floor: f64) -> Bounded {
        if self.v > floor { self } else { exact(floor) }
    }
}

impl Add for Bounded {
    type Output = Bounded;
    fn add(self, o: Bounded) -> Bounded {
        Bounded {
            v: self.v + o.v,
            m: self.m + o.m,
        }
    }
}

impl Sub for Bounded {
    type Output = Bounded;
    fn sub(self, o: Bounded) -> Bounded {
        Bounded {
            v: self.v - o.v,
            m: self.m + o.m,
        }
    }
}

impl Mul for Bounded {
    type Output = Bounded;
    /// `δ(ab) = |b| δa + |a| δb`, plus the product's rounding.
    fn mul(self, o: Bounded) -> Bounded {
        let v = self.v * o.v;
        Bounded {
            v,
            m: v.abs() + o.v.abs() * self.m + self.v.abs() * o.m,
        }
    }
}

impl Div for Bounded {
    type Output = Bounded;
    /// `δ(a/b) = δa/|b| + |a| δb / b²`, plus the quotient's rounding.
    fn div(self, o: Bounded) -> Bounded {
        let v = self.v / o.v;
        Bounded {
            v,
            m: v.abs() + self.m / o.v.abs() + self.v.abs() * o.m / (o.v * o.v),
        }
    }
}

impl Neg for Bounded {
    type Output = Bounded;
    fn neg(self) -> Bounded {
        Bounded {
            v: -self.v,
            m: self.m,
        }
    }
}

impl Mul<f64> for Bounded {
    type Output = Bounded;
    fn mul(self, c: f64) -> Bounded {
        self * exact(c)
    }
}

impl Add<f64> for Bounded {
    type Output = Bounded;
    fn add(self, c: f64) -> Bounded {
        self + exact(c)
    }
}

impl Sub<f64> for Bounded {
    type Output = Bounded;
    fn sub(self, c: f64) -> Bounded {
        self - exact(c)
    }
}
