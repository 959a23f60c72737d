//! Predict, then reveal: a change to the car (`cr*2`: Cr doubled; `cs:900`: the damper set to
//! 900 N·s/m both ways) and a quantity the student predicts the direction and size of the
//! change of, before the page applies it and shows both results side by side.

use super::{Quantity, Subject};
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

/// A change of one parameter (or of the several a key stands for: the quarter car's `cs`, both
/// damper coefficients).
#[derive(Debug)]
pub struct Change<S: Subject> {
    /// The parameter's key (`ms`, … `cr`, or `cs`).
    pub key: &'static str,
    /// By how much.
    pub amount: Amount,
    /// The model.
    pub subject: std::marker::PhantomData<S>,
}

impl<S: Subject> Clone for Change<S> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<S: Subject> Copy for Change<S> {}

impl<S: Subject> PartialEq for Change<S> {
    fn eq(&self, o: &Self) -> bool {
        self.key == o.key && self.amount == o.amount
    }
}

impl<S: Subject> Change<S> {
    /// Reads `cr*2` or `cs:900`; the message says what is allowed.
    pub fn parse(text: &str) -> Result<Change<S>, String> {
        let t = text.trim();
        let bad =
            || format!("change \"{t}\": a parameter's key ({}) and *FACTOR or :VALUE, e.g. cr*2", S::param_keys());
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
        let (key, _) = S::params(key).ok_or_else(bad)?;
        Ok(Change { key, amount, subject: std::marker::PhantomData })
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
    pub fn apply(self, case: &S::Case) -> Result<S::Case, String> {
        let mut out = case.clone();
        for p in S::params(self.key).map_or(&[][..], |(_, p)| p) {
            let v = match self.amount {
                Amount::Factor(f) => S::get(case, p) * f,
                Amount::Value(v) => v,
            };
            S::set(&mut out, p, v).map_err(|e| format!("change {}: {e}", self.text()))?;
        }
        Ok(out)
    }

    /// The change in words, never naming the old value (it may be hidden).
    pub fn words(self) -> String {
        let symbol = S::words(self.key);
        match self.amount {
            Amount::Factor(2.0) => format!("Doubling {symbol}"),
            Amount::Factor(0.5) => format!("Halving {symbol}"),
            Amount::Factor(f) => format!("Multiplying {symbol} by {f}"),
            Amount::Value(v) => {
                let unit =
                    S::params(self.key).and_then(|(_, p)| p.first().and_then(|k| S::spec(k))).map_or("", |s| s.unit);
                format!("Setting {symbol} to {v} {unit}")
            }
        }
    }
}

/// A prediction asked before a change is shown.
#[derive(Debug)]
pub struct Prediction<S: Subject> {
    /// What changes.
    pub change: Change<S>,
    /// What the student predicts the change of.
    pub quantity: S::Quantity,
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
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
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

impl<S: Subject> Clone for Prediction<S> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<S: Subject> Copy for Prediction<S> {}

impl<S: Subject> PartialEq for Prediction<S> {
    fn eq(&self, o: &Self) -> bool {
        self.change == o.change && self.quantity == o.quantity
    }
}

impl<S: Subject> Prediction<S> {
    /// The question as the student reads it.
    pub fn question(self) -> String {
        format!("{}: will {} go up or down, and by about how much?", self.change.words(), self.quantity.label())
    }

    /// Before and after, each by the quantity's own computation.
    pub fn outcome(self, case: &S::Case, settings: &SolverSettings) -> Result<Outcome, String> {
        let before = self.quantity.value(case, settings)?;
        let after = self.quantity.value(&self.change.apply(case)?, settings)?;
        Ok(Outcome { before, after })
    }
}
