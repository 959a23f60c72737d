//! The elements models are built from, by the events they report: a new element (a seat's end
//! stops) lists its event kinds here, so that a run read back (the page's worker replies) knows
//! them again. The seam itself never enumerates them ([`crate::system::events`]).

use crate::system::events::EventKind;

/// Every element's event kinds.
pub const EVENT_KINDS: &[&[EventKind]] =
    &[&crate::corner::events::ALL, &crate::corner::actuator::events::ALL, &crate::seat::system::events::ALL];

/// Every element's end stops by their (contact, release) kinds: the corner's bump and rebound
/// stops, the seat's compression and rebound stops.
pub const STOP_KINDS: &[(EventKind, EventKind)] = &[
    (crate::corner::events::BUMP_STOP_CONTACT, crate::corner::events::BUMP_STOP_RELEASE),
    (crate::corner::events::REBOUND_STOP_CONTACT, crate::corner::events::REBOUND_STOP_RELEASE),
    (
        crate::seat::system::events::SEAT_STOP_COMPRESSION_CONTACT,
        crate::seat::system::events::SEAT_STOP_COMPRESSION_RELEASE,
    ),
    (crate::seat::system::events::SEAT_STOP_REBOUND_CONTACT, crate::seat::system::events::SEAT_STOP_REBOUND_RELEASE),
];

/// The intervals element `part` spent on any end stop (contact to release), in time order, s.
pub fn on_any_stop(
    events: &[crate::solve::Event],
    part: Option<crate::solve::PartIndex>,
    t_end_s: f64,
) -> Vec<(f64, f64)> {
    STOP_KINDS.iter().fold(Vec::new(), |all, (on, off)| {
        crate::solve::intervals::merged(all, crate::solve::intervals::intervals(events, *on, *off, part, t_end_s))
    })
}

/// An event kind is read back by its key, among the kinds the elements define (here, so that
/// the seam, `crate::system`, imports no element).
impl<'de> serde::Deserialize<'de> for EventKind {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let key = std::borrow::Cow::<'de, str>::deserialize(d)?;
        event_kind(&key)
            .ok_or_else(|| serde::de::Error::custom(format!("unknown event kind '{}'", crate::params::shortened(&key))))
    }
}

/// The event kind of a key, if an element defines it.
pub fn event_kind(key: &str) -> Option<EventKind> {
    EVENT_KINDS.iter().flat_map(|kinds| kinds.iter()).copied().find(|k| k.key() == key)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_kind_is_found_by_its_key_and_keys_are_unique() {
        let all: Vec<EventKind> = EVENT_KINDS.iter().flat_map(|k| k.iter()).copied().collect();
        for k in &all {
            assert_eq!(event_kind(k.key()), Some(*k));
            assert_eq!(all.iter().filter(|o| o.key() == k.key()).count(), 1, "{}", k.key());
        }
        assert_eq!(event_kind("no_such_event"), None);
        assert_eq!(crate::corner::events::LIFT_OFF.name(), "LiftOff");
    }
}
