//! Predict, then reveal: a change to the car (`cr*2`: Cr doubled; `cs:900`: the damper set to
//! 900 N·s/m both ways) and a quantity the student predicts the direction and size of the
//! change of, before the page applies it and shows both results side by side.

use super::{Case, Quantity, car_params};
use crate::number::parse_number;
use crate::solve::SolverSettings;

/// How the change moves its parameter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Amount {
    /// Multiplied by a factor (`*2`).
    Factor(f64),
    /// Set to a value in the table's unit (`:900`).
    Value(f64),
}

/// A change of one parameter (`cs`: both damper coefficients).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Change {
    /// The parameter's key (`ms`, … `cr`, or `cs`).
    pub key: &'static str,
    /// By how much.
    pub amount: Amount,
}

impl Change {
    /// Reads `cr*2` or `cs:900`; the message says what is allowed.
    pub fn parse(text: &str) -> Result<Change, String> {
        let t = text.trim();
        let bad = || format!("change \"{t}\": a car parameter's key and *FACTOR or :VALUE, e.g. cr*2 or cs:900");
        let (key, amount) = if let Some((k, f)) = t.split_once('*') {
            let f = parse_number(f.trim()).ok_or_else(bad)?;
            if !(f.is_finite() && f > 0.0 && f != 1.0) {
                return Err(format!("change \"{t}\": the factor must be positive and not 1"));
            }
            (k.trim(), Amount::Factor(f))
        } else if let Some((k, v)) = t.split_once(':') {
            let v = parse_number(v.trim()).ok_or_else(bad)?;
            (k.trim(), Amount::Value(v))
        } else {
            return Err(bad());
        };
        let params = car_params(key).ok_or_else(bad)?;
        let key = if params.len() == 1 { params[0].spec().key } else { "cs" };
        Ok(Change { key, amount })
    }

    /// As a link writes it.
    pub fn text(self) -> String {
        match self.amount {
            Amount::Factor(f) => format!("{}*{f}", self.key),
            Amount::Value(v) => format!("{}:{v}", self.key),
        }
    }

    /// The case with the change applied, checked by the table (a change past its range is
    /// refused with the table's message).
    pub fn apply(self, case: &Case) -> Result<Case, String> {
        let mut out = *case;
        for &p in car_params(self.key).unwrap_or_default() {
            let v = match self.amount {
                Amount::Factor(f) => case.input.car.get(p) * f,
                Amount::Value(v) => v,
            };
            out.input.car.set(p, v).map_err(|e| format!("change {}: {e}", self.text()))?;
        }
        Ok(out)
    }

    /// The change in words, never naming the old value (it may be hidden).
    pub fn words(self) -> String {
        let symbol = if self.key == "cs" {
            "the damper (Cc and Cr)".to_string()
        } else {
            car_params(self.key).and_then(|p| p.first().map(|p| p.spec().symbol.to_string())).unwrap_or_default()
        };
        match self.amount {
            Amount::Factor(2.0) => format!("Doubling {symbol}"),
            Amount::Factor(0.5) => format!("Halving {symbol}"),
            Amount::Factor(f) => format!("Multiplying {symbol} by {f}"),
            Amount::Value(v) => {
                let unit = car_params(self.key).and_then(|p| p.first().map(|p| p.spec().unit)).unwrap_or("");
                format!("Setting {symbol} to {v} {unit}")
            }
        }
    }
}

/// A prediction asked before a change is shown.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Prediction {
    /// What changes.
    pub change: Change,
    /// What the student predicts the change of.
    pub quantity: Quantity,
}

/// Which way a student says the quantity goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Direction {
    /// Up by more than 2 %.
    Up,
    /// Within ±2 %.
    Same,
    /// Down by more than 2 %.
    Down,
}

/// What the change did: the values before and after, and its direction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outcome {
    /// The value for the car as handed out.
    pub before: f64,
    /// The value after the change.
    pub after: f64,
}

impl Outcome {
    /// The relative change, after/before − 1 (0 when both are zero; infinite from zero).
    pub fn relative(self) -> f64 {
        if self.before == 0.0 {
            if self.after == 0.0 { 0.0 } else { f64::INFINITY.copysign(self.after) }
        } else {
            self.after / self.before - 1.0
        }
    }

    /// Up, the same (within ±2 %, or both zero), or down.
    pub fn direction(self) -> Direction {
        let r = self.relative();
        if r > 0.02 {
            Direction::Up
        } else if r < -0.02 {
            Direction::Down
        } else {
            Direction::Same
        }
    }
}

impl Prediction {
    /// The question as the student reads it.
    pub fn question(self) -> String {
        format!("{}: will {} go up or down, and by about how much?", self.change.words(), self.quantity.label())
    }

    /// Before and after, each by the quantity's own computation.
    pub fn outcome(self, case: &Case, settings: &SolverSettings) -> Result<Outcome, String> {
        let before = self.quantity.value(case, settings)?;
        let after = self.quantity.value(&self.change.apply(case)?, settings)?;
        Ok(Outcome { before, after })
    }
}
