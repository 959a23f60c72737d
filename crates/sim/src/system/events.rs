//! What a model's switches mean: the kinds of event a run reports and the corner they happen
//! at (a model with two axles names it).

use serde::{Deserialize, Serialize};

/// An axle of a model with two (the half car's front and rear).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Axle {
    /// The front axle.
    Front,
    /// The rear axle.
    Rear,
}

impl Axle {
    /// Both, front first.
    pub const ALL: [Axle; 2] = [Axle::Front, Axle::Rear];

    /// `front` / `rear`: the suffix of parameter keys (`ks-front`) and JSON keys.
    pub fn key(self) -> &'static str {
        match self {
            Axle::Front => "front",
            Axle::Rear => "rear",
        }
    }
}

/// What happened at an event.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EventKind {
    /// Tire force reached zero: the wheel leaves the road.
    LiftOff,
    /// Tire force rose from zero: the wheel is back on the road.
    TouchDown,
    /// The damper started extending (Cr acts from here).
    ReboundStart,
    /// The damper started compressing (Cc acts from here).
    CompressionStart,
    /// The damper velocity passed a knee outwards: the high-speed coefficient (Crh or Cch) acts.
    HighSpeedStart,
    /// The damper velocity came back inside the knees: Cr or Cc acts again.
    HighSpeedEnd,
    /// The suspension touched the bump stop (compression travel beyond gc).
    BumpStopContact,
    /// It left the bump stop.
    BumpStopRelease,
    /// The suspension reached the rebound stop (extension beyond gr).
    ReboundStopContact,
    /// It left the rebound stop.
    ReboundStopRelease,
    /// The body's velocity entered an on-off skyhook damper's switching band |żs| ≤ ε: the
    /// damper switches between c_max and c_min across it, or holds the body still in it.
    SwitchBandEntry,
    /// It left the band: the damper gives c_max or c_min again.
    SwitchBandExit,
}

/// A located event.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Event {
    /// What.
    pub kind: EventKind,
    /// When, s.
    pub t_s: f64,
    /// At which corner, for a model with more than one. (Serialised always, as binary formats
    /// need; the JSON exports leave it out for a one-corner model: `crate::export::events_json`.)
    pub axle: Option<Axle>,
}
