//! Output channels: what a CSV column, a JSON key and a chart series is ([`Channel`]: key,
//! label, unit), each with the function that computes it from one evaluation of the model
//! ([`ChannelDef`]), in one list per model; and the values of any of them over a run computed
//! from the record when asked ([`Traces`]), not stored for every run.

use serde::Serialize;

use super::SwitchedSystem;
use super::record::Record;
use crate::error::SimError;

/// One named output of a model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Channel {
    /// The key: CSV header, JSON key (with its unit: `sprung_accel_m_s2`).
    pub key: &'static str,
    /// For people: "Body acceleration z̈s".
    pub label: &'static str,
    /// SI unit ("" for a flag).
    pub unit: &'static str,
    /// A yes/no value (1 or 0), written `true`/`false` in JSON.
    pub flag: bool,
}

impl Channel {
    /// A channel of a number.
    pub const fn of(key: &'static str, label: &'static str, unit: &'static str) -> Self {
        Self { key, label, unit, flag: false }
    }

    /// A yes/no channel.
    pub const fn flag(key: &'static str, label: &'static str) -> Self {
        Self { key, label, unit: "", flag: true }
    }
}

/// A channel with its value: `value(ctx, eval, state, arg)`, `ctx` the model's parameters and
/// `arg` which of several alike elements (the corner of a per-corner channel).
pub struct ChannelDef<C, E, V> {
    /// What it is.
    pub channel: Channel,
    /// Its value at one instant.
    pub value: fn(&C, &E, &V, usize) -> f64,
    /// The element it is of (0 for a channel of the whole model).
    pub arg: usize,
}

impl<C, E, V> ChannelDef<C, E, V> {
    /// A channel of the whole model.
    pub const fn new(channel: Channel, value: fn(&C, &E, &V, usize) -> f64) -> Self {
        Self { channel, value, arg: 0 }
    }

    /// A channel of element `arg`.
    pub const fn at(channel: Channel, value: fn(&C, &E, &V, usize) -> f64, arg: usize) -> Self {
        Self { channel, value, arg }
    }
}

/// A model whose channels can be computed from its record.
pub trait Channels: SwitchedSystem {
    /// What the channels' functions read besides the evaluation and the state (the car).
    type Ctx;
    /// The model's parameters as the channels read them.
    fn ctx(&self) -> &Self::Ctx;
    /// Every channel, in the order CSV columns and JSON keys follow.
    fn channel_defs(&self) -> &[ChannelDef<Self::Ctx, Self::Eval, Self::State>];
    /// Every channel's description, in order.
    fn channels(&self) -> Vec<Channel> {
        self.channel_defs().iter().map(|d| d.channel).collect()
    }
}

/// `traces["zs_m"]`: the values of a channel (or `t_s`) the caller computed, as a map's index
/// is: a key not among them is a programming error and panics naming it and the channels
/// computed (never an empty series). A key from outside (a chart's, a user's) goes through
/// [`Traces::require`], which names it in an error instead.
impl std::ops::Index<&str> for Traces {
    type Output = [f64];
    fn index(&self, key: &str) -> &[f64] {
        match self.require(key) {
            Ok(v) => v,
            Err(e) => panic!("{e}"),
        }
    }
}

/// The values of some channels over a run, computed from its record.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Traces {
    /// Time, s.
    pub t_s: Vec<f64>,
    /// The channels computed, with their values at every time.
    pub columns: Vec<(Channel, Vec<f64>)>,
}

impl Traces {
    /// Computes every channel of `model` over `record`.
    pub fn all<M: Channels>(model: &M, record: &Record<M::State, M::Seg>) -> Self {
        let defs = model.channel_defs();
        Self::compute(model, record, &(0..defs.len()).collect::<Vec<_>>())
    }

    /// Computes the channels named by `keys` over `record`; a key the model does not have is
    /// an error naming it and the model's channels.
    pub fn of<M: Channels>(model: &M, record: &Record<M::State, M::Seg>, keys: &[&str]) -> Result<Self, SimError> {
        let defs = model.channel_defs();
        let which = keys
            .iter()
            .map(|k| {
                defs.iter().position(|d| d.channel.key == *k).ok_or_else(|| SimError::UnknownChannel {
                    key: crate::params::shortened(k),
                    allowed: defs.iter().map(|d| d.channel.key).collect::<Vec<_>>().join(", "),
                })
            })
            .collect::<Result<Vec<usize>, SimError>>()?;
        Ok(Self::compute(model, record, &which))
    }

    fn compute<M: Channels>(model: &M, record: &Record<M::State, M::Seg>, which: &[usize]) -> Self {
        let defs = model.channel_defs();
        let ctx = model.ctx();
        let mut columns: Vec<(Channel, Vec<f64>)> =
            which.iter().map(|&i| (defs[i].channel, Vec::with_capacity(record.len()))).collect();
        for ((t, y), seg) in record.t_s.iter().zip(&record.y).zip(&record.seg) {
            let e = model.eval(*seg, *t, y, None);
            for (col, &i) in columns.iter_mut().zip(which) {
                let d = &defs[i];
                col.1.push((d.value)(ctx, &e, y, d.arg));
            }
        }
        Self { t_s: record.t_s.clone(), columns }
    }

    /// The values of channel `key`, if computed.
    pub fn get(&self, key: &str) -> Option<&[f64]> {
        self.columns.iter().find(|(c, _)| c.key == key).map(|(_, v)| v.as_slice())
    }

    /// The values of channel `key` (or `t_s`), or an error naming it and the channels computed.
    pub fn require(&self, key: &str) -> Result<&[f64], SimError> {
        if key == "t_s" {
            return Ok(&self.t_s);
        }
        self.get(key).ok_or_else(|| SimError::UnknownChannel {
            key: crate::params::shortened(key),
            allowed: self.columns.iter().map(|(c, _)| c.key).collect::<Vec<_>>().join(", "),
        })
    }

    /// The time and every channel computed, `t_s` first, as `(key, values)`.
    pub fn iter(&self) -> impl Iterator<Item = (&str, &[f64])> {
        std::iter::once(("t_s", self.t_s.as_slice())).chain(self.columns.iter().map(|(c, v)| (c.key, v.as_slice())))
    }

    /// The traces as CSV: `t_s` and one column per channel (a flag as 0 or 1).
    pub fn to_csv(&self) -> String {
        let mut out = String::from("t_s");
        for (c, _) in &self.columns {
            out.push(',');
            out.push_str(c.key);
        }
        out.push('\n');
        for (i, t) in self.t_s.iter().enumerate() {
            out.push_str(&t.to_string());
            for (c, v) in &self.columns {
                out.push(',');
                if c.flag {
                    out.push_str(if v[i] != 0.0 { "1" } else { "0" });
                } else {
                    out.push_str(&v[i].to_string());
                }
            }
            out.push('\n');
        }
        out
    }

    /// The traces as a JSON object: `t_s` and one array per channel (a flag as booleans).
    pub fn to_json(&self) -> serde_json::Value {
        let mut map = serde_json::Map::new();
        map.insert("t_s".into(), serde_json::json!(self.t_s));
        for (c, v) in &self.columns {
            let value = if c.flag {
                serde_json::json!(v.iter().map(|x| *x != 0.0).collect::<Vec<bool>>())
            } else {
                serde_json::json!(v)
            };
            map.insert(c.key.to_string(), value);
        }
        serde_json::Value::Object(map)
    }
}

#[cfg(test)]
mod index_tests {
    use super::*;

    #[test]
    #[should_panic(expected = "no output channel 'zs_mm': allowed zs_m")]
    fn a_channel_not_computed_is_named_not_an_empty_series() {
        let t = Traces { t_s: vec![0.0, 1.0], columns: vec![(Channel::of("zs_m", "Body", "m"), vec![0.0, 0.1])] };
        assert_eq!(&t["zs_m"], &[0.0, 0.1]);
        assert_eq!(&t["t_s"], &[0.0, 1.0]);
        let _ = &t["zs_mm"];
    }
}
