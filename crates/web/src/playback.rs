//! Playback of the bump time history: a cursor time, play/pause, speed. The animation only
//! indexes the existing time history; it never re-runs the simulation.

use std::rc::Rc;

use yew::Reducible;

/// Playback speeds offered: real time, 1/10, 1/50.
pub const SPEEDS: [(f64, &str); 3] = [(1.0, "real time"), (0.1, "1/10"), (0.02, "1/50")];

/// Where the animation is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Playback {
    /// Cursor time, s.
    pub t_s: f64,
    /// Playing.
    pub playing: bool,
    /// Simulated seconds per real second.
    pub speed: f64,
    /// Length of the time history, s.
    pub duration_s: f64,
}

impl Default for Playback {
    fn default() -> Self {
        Self { t_s: 0.0, playing: false, speed: 0.1, duration_s: 2.0 }
    }
}

/// What the user (or the frame loop) did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PlayAction {
    /// A frame passed (real seconds).
    Tick(f64),
    /// Jump to a time (scrubber, chart).
    Seek(f64),
    /// Play or pause.
    Toggle,
    /// One step of `dt` seconds forward (+1) or back (−1); pauses.
    Step(i32, f64),
    /// A new playback speed.
    Speed(f64),
    /// The time history changed length.
    Duration(f64),
}

impl Reducible for Playback {
    type Action = PlayAction;

    fn reduce(self: Rc<Self>, action: PlayAction) -> Rc<Self> {
        let mut p = *self;
        match action {
            PlayAction::Tick(dt) => {
                if p.playing {
                    p.t_s += dt * p.speed;
                    if p.t_s >= p.duration_s {
                        p.t_s = p.duration_s;
                        p.playing = false;
                    }
                }
            }
            PlayAction::Seek(t) => {
                p.t_s = if t.is_finite() { t.clamp(0.0, p.duration_s) } else { p.t_s };
                p.playing = false;
            }
            PlayAction::Toggle => {
                if !p.playing && p.t_s >= p.duration_s {
                    p.t_s = 0.0; // play again from the start
                }
                p.playing = !p.playing;
            }
            PlayAction::Step(dir, dt) => {
                p.playing = false;
                p.t_s = (p.t_s + f64::from(dir.signum()) * dt).clamp(0.0, p.duration_s);
            }
            PlayAction::Speed(s) => p.speed = s,
            PlayAction::Duration(d) => {
                p.duration_s = d;
                p.t_s = p.t_s.min(d);
            }
        }
        Rc::new(p)
    }
}

/// The index of the output sample nearest `t` on a uniform grid of `n` points over `duration`.
pub fn sample_index(t: f64, duration: f64, n: usize) -> usize {
    if n < 2 || duration <= 0.0 || !t.is_finite() {
        return 0;
    }
    ((t / duration * (n - 1) as f64).round().max(0.0) as usize).min(n - 1)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn play_pause_seek_step() {
        let p = Rc::new(Playback::default());
        let p = p.reduce(PlayAction::Toggle);
        assert!(p.playing);
        let p = p.reduce(PlayAction::Tick(1.0));
        assert!((p.t_s - 0.1).abs() < 1e-12, "1/10 speed");
        let p = p.reduce(PlayAction::Seek(1.5));
        assert!(!p.playing && p.t_s == 1.5);
        let p = p.reduce(PlayAction::Step(1, 0.001));
        assert!((p.t_s - 1.501).abs() < 1e-12);
        let p = p.reduce(PlayAction::Seek(99.0));
        assert_eq!(p.t_s, 2.0);
        let p = p.reduce(PlayAction::Toggle);
        assert!(p.playing && p.t_s == 0.0, "replays from the start");
        let p = p.reduce(PlayAction::Speed(1.0)).reduce(PlayAction::Tick(5.0));
        assert!(!p.playing && p.t_s == 2.0, "stops at the end");
        assert_eq!(p.reduce(PlayAction::Duration(1.0)).t_s, 1.0);
        assert_eq!(sample_index(1.0, 2.0, 2001), 1000);
        assert_eq!(sample_index(-1.0, 2.0, 2001), 0);
        assert_eq!(sample_index(9.0, 2.0, 2001), 2000);
    }
}
