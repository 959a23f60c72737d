//! The tracked quantities of a run, from every accepted step (five dense-output samples each,
//! maxima refined by Brent's search on the dense output), not from the plotting grid.

use crate::numeric::{brent_max, illinois};
use crate::ode::Step;
use crate::system::{StateVec, SwitchedSystem, TrackKind};

/// The dense-output fractions of a step at which every step is sampled.
pub(crate) const THETAS: [f64; 5] = [0.0, 0.25, 0.5, 0.75, 1.0];

/// The dense output of one step at [`THETAS`] with the model's evaluations there: shared by
/// event location and the tracks.
pub(crate) struct Samples<V, E> {
    pub ys: [V; 5],
    pub evals: [E; 5],
}

impl<V: StateVec, E: Copy> Samples<V, E> {
    /// The samples of `step` on segment `seg`, given the evaluation at its end (the integrator's
    /// last stage evaluated it at (t1, y1)) and, where known, at its start (the previous step's
    /// end on the same segment): three new evaluations a step instead of five.
    pub fn of<S: SwitchedSystem<State = V, Eval = E>>(
        model: &S,
        seg: S::Seg,
        step: &Step<V>,
        start: Option<E>,
        end: E,
    ) -> Self {
        let mut ys = THETAS.map(|th| step.at(th));
        ys[4] = step.y1;
        let at = |k: usize| model.eval(seg, step.t0 + THETAS[k] * step.h, &ys[k], None);
        let evals = [start.unwrap_or_else(|| at(0)), at(1), at(2), at(3), end];
        Self { ys, evals }
    }
}

/// A maximum and when it occurs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Peak {
    /// The largest value (−∞ before any sample).
    pub value: f64,
    /// When, s.
    pub t_s: f64,
}

/// Running maximum of one quantity, refined by Brent's search within a step.
#[derive(Debug, Clone, Copy)]
struct Tracker {
    best: f64,
    t: f64,
}

impl Tracker {
    fn new() -> Self {
        Self { best: f64::NEG_INFINITY, t: 0.0 }
    }

    /// Offers the samples of one step (values at θ = 0, ¼, ½, ¾, 1). Around every sample that,
    /// with the curvature the samples show, could hide a value above the best so far, a
    /// Brent search on the dense output finds the local maximum.
    /// (`q` is a trait object: one copy of the search serves every tracker, which keeps the
    /// page's WebAssembly small.)
    // Natively inlined into each call (3 % of a run); in the page one copy.
    #[cfg_attr(not(target_arch = "wasm32"), inline(always))]
    fn offer<V: StateVec>(&mut self, samples: &[f64; 5], step: &Step<V>, q: &dyn Fn(f64) -> f64) {
        // Between samples a smooth q can exceed them by about |Δ²q|/8 (quadratic model);
        // twice that, plus rounding, is the margin.
        let d2 = (1..4).map(|k| (samples[k - 1] - 2.0 * samples[k] + samples[k + 1]).abs()).fold(0.0, f64::max);
        let margin = 0.25 * d2 + 1e-12 * self.best.abs().max(1e-300);
        for (k, &v) in samples.iter().enumerate() {
            if v > self.best {
                self.best = v;
                self.t = step.t0 + k as f64 / 4.0 * step.h;
            }
        }
        if samples.iter().all(|&v| v + margin < self.best) {
            return; // nothing here can reach the best so far
        }
        // The slope at each end of the step, from the parabola through its three samples: a
        // step's end sample that is a maximum and still rising (or, at the start, falling
        // away) is the maximum near it, no search needed; nor where the parabola is flat there
        // to within the slopes' rounding, 8 ulp of the largest sample (a quantity that stays at
        // zero: a symmetric car's roll, a tire's force in flight, which were searched twice in
        // every step). An end sample below its neighbour has no top of its own either: a top
        // between them is the inner sample's, whose parabola then has its top between them.
        let (lo, hi) = samples.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| (lo.min(v), hi.max(v)));
        let flat = 1e-15 * lo.abs().max(hi.abs());
        // Samples that differ by rounding only (a static load): nothing to find between them.
        if hi - lo <= 8.0 * flat {
            return;
        }
        let rising_at_end = 3.0 * samples[4] - 4.0 * samples[3] + samples[2] >= -flat || samples[3] > samples[4];
        let falling_from_start = -3.0 * samples[0] + 4.0 * samples[1] - samples[2] <= flat || samples[1] > samples[0];
        // Around an inner sample, the parabola through it and its neighbours: unless it is
        // concave with its top between them, the samples are the highest values there.
        let top_between = |k: usize| {
            let (a, b, c) = (samples[k - 1], samples[k], samples[k + 1]);
            let curvature = a - 2.0 * b + c;
            curvature < 0.0 && (a - c).abs() < -2.0 * curvature
        };
        for (k, &v) in samples.iter().enumerate() {
            let no_top = match k {
                0 => falling_from_start,
                4 => rising_at_end,
                _ => !top_between(k),
            };
            if v + margin < self.best || no_top {
                continue;
            }
            let centre = k as f64 / 4.0;
            // θ to 1e-7 of the step (about √ε, below which a flat top cannot be told apart
            // from its neighbours in double precision): the time to 1e-9 s, the value to
            // rounding (it is flat to second order there).
            let (th, val) = brent_max(q, (centre - 0.25).max(0.0), (centre + 0.25).min(1.0), 1e-7);
            if val > self.best {
                self.best = val;
                self.t = step.t0 + th * step.h;
            }
        }
    }
}

/// The last step in which a quantity was at or above its threshold, the segment, and the θ of
/// that sample.
type Exceedance<V, Seg> = Option<(Step<V>, Seg, f64)>;

/// What the tracks found over a run.
#[derive(Debug, Clone, PartialEq)]
pub struct TrackResults {
    /// For each track: its maximum ([`TrackKind::Max`]), its integral in `value`
    /// ([`TrackKind::Integral`]), or the last time at or above its threshold in `t_s`
    /// ([`TrackKind::LastAbove`]: `value` 1 if it ever was, with `t_s` the crossing below after
    /// it; `value` 0 if never; `value` +∞ if still above at the end).
    pub peaks: Vec<Peak>,
}

impl TrackResults {
    /// Track `k`'s maximum.
    pub fn max(&self, k: usize) -> Peak {
        self.peaks[k]
    }

    /// Track `k`'s integral.
    pub fn integral(&self, k: usize) -> f64 {
        self.peaks[k].value
    }

    /// Track `k`'s last time at or above its threshold: `None` if it still was at the end,
    /// `Some(0)` if it never was.
    pub fn last_above(&self, k: usize) -> Option<f64> {
        let p = self.peaks[k];
        if p.value.is_infinite() {
            None
        } else if p.value == 0.0 {
            Some(0.0)
        } else {
            Some(p.t_s)
        }
    }
}

/// Everything the tracks need, gathered from the accepted steps.
pub(crate) struct Collector<V: StateVec, Seg> {
    kinds: Vec<TrackKind>,
    maxima: Vec<Tracker>,
    integrals: Vec<f64>,
    exceeded: Vec<Exceedance<V, Seg>>,
    /// The tracks' values at a step's five samples, sample-major (room kept from step to step).
    values: Vec<f64>,
}

impl<V: StateVec, Seg: Copy> Collector<V, Seg> {
    pub fn new(kinds: &[TrackKind]) -> Self {
        let n = kinds.len();
        Self {
            kinds: kinds.to_vec(),
            maxima: vec![Tracker::new(); n],
            integrals: vec![0.0; n],
            exceeded: vec![None; n],
            values: vec![0.0; 5 * n],
        }
    }

    /// Takes in one accepted step on road segment `seg`, sampled at [`THETAS`] in `smp`.
    pub fn take_step<S: SwitchedSystem<State = V, Seg = Seg>>(
        &mut self,
        model: &S,
        seg: Seg,
        step: &Step<V>,
        smp: &Samples<V, S::Eval>,
    ) {
        let n = self.kinds.len();
        for (k, row) in self.values.chunks_exact_mut(n.max(1)).enumerate().take(5) {
            model.track_values(&smp.ys[k], &smp.evals[k], &mut row[..n]);
        }
        // Boole's rule on the five samples (each step lies on one side of every kink, so each
        // integrand is smooth on it).
        let boole = |q: [f64; 5]| step.h / 90.0 * (7.0 * q[0] + 32.0 * q[1] + 12.0 * q[2] + 32.0 * q[3] + 7.0 * q[4]);
        for (j, kind) in self.kinds.iter().enumerate() {
            let v = &self.values;
            let samples = [v[j], v[n + j], v[2 * n + j], v[3 * n + j], v[4 * n + j]];
            match *kind {
                TrackKind::Max => {
                    let q = |th: f64| {
                        let y = step.at(th);
                        model.track_value(&y, &model.eval(seg, step.t0 + th * step.h, &y, None), j)
                    };
                    self.maxima[j].offer(&samples, step, &q);
                }
                TrackKind::Integral => self.integrals[j] += boole(samples),
                TrackKind::LastAbove(threshold) => {
                    if let Some(k) = (0..5).rev().find(|&k| samples[k] >= threshold) {
                        self.exceeded[j] = Some((*step, seg, THETAS[k]));
                    }
                }
                TrackKind::Unused => {}
            }
        }
    }

    /// The summaries over a run that ended at `duration_s`.
    pub fn finish<S: SwitchedSystem<State = V, Seg = Seg>>(&self, model: &S, duration_s: f64) -> TrackResults {
        let peaks = self
            .kinds
            .iter()
            .enumerate()
            .map(|(j, kind)| match *kind {
                TrackKind::Max => Peak { value: self.maxima[j].best, t_s: self.maxima[j].t },
                TrackKind::Integral => Peak { value: self.integrals[j], t_s: duration_s },
                TrackKind::Unused => Peak { value: 0.0, t_s: 0.0 },
                TrackKind::LastAbove(threshold) => match self.exceeded[j] {
                    None => Peak { value: 0.0, t_s: 0.0 },
                    Some((step, _, theta)) if step.t0 + theta * step.h >= duration_s - 1e-12 => {
                        Peak { value: f64::INFINITY, t_s: duration_s }
                    }
                    Some((step, seg, theta)) => {
                        // Where it falls below the threshold after its last sample at or above.
                        let excess = |th: f64| {
                            let y = step.at(th);
                            model.track_value(&y, &model.eval(seg, step.t0 + th * step.h, &y, None), j) - threshold
                        };
                        let hi = (theta + 0.25).min(1.0);
                        let (ga, gb) = (excess(theta), excess(hi));
                        let th = if ga >= 0.0 && gb < 0.0 { illinois(excess, theta, hi, ga, gb) } else { theta };
                        Peak { value: 1.0, t_s: step.t0 + th * step.h }
                    }
                },
            })
            .collect();
        TrackResults { peaks }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ode::{self, Tolerances};
    use std::cell::Cell;

    /// A step of y' = 1 from t = 0 over 1 s (its dense output is θ).
    fn unit_step() -> Step<[f64; 1]> {
        let tol = Tolerances { rel_tol: 1e-8, abs_tol: 1e-10 };
        ode::step(&mut |_, _| [1.0], 0.0, &[0.0], &[1.0], 1.0, &tol)
    }

    /// Offers `samples` of `q` on the unit step; returns the tracker and how often `q` was read.
    fn offered(samples: [f64; 5], q: impl Fn(f64) -> f64, best: f64) -> (Tracker, usize) {
        let step = unit_step();
        let calls = Cell::new(0);
        let counted = |th: f64| {
            calls.set(calls.get() + 1);
            q(th)
        };
        let mut tracker = Tracker { best, t: 0.0 };
        tracker.offer(&samples, &step, &counted);
        (tracker, calls.get())
    }

    #[test]
    fn a_quantity_that_stays_at_zero_is_not_searched() {
        // A symmetric car's roll: every sample 0 (the old ends' tests searched it twice a step).
        let (tracker, calls) = offered([0.0; 5], |_| 0.0, f64::NEG_INFINITY);
        assert_eq!((tracker.best, calls), (0.0, 0));
        // Flat to rounding at a static load.
        let load = -2_755.413_658_536_585;
        let (_, calls) = offered([load, load + 4.5e-13, load, load - 4.5e-13, load], |_| load, f64::NEG_INFINITY);
        assert_eq!(calls, 0);
    }

    #[test]
    fn an_end_sample_below_its_neighbour_is_not_searched_but_a_top_between_samples_is_found() {
        // Rising through the step: the largest value is the last sample, no search.
        let rising = |th: f64| th * th * th;
        let (tracker, calls) = offered([0.0, 1.0 / 64.0, 0.125, 27.0 / 64.0, 1.0], rising, -1.0);
        assert_eq!((tracker.best, tracker.t, calls), (1.0, 1.0, 0));
        // A top at θ = 0.4 between the samples: found by the search, to rounding.
        let top = |th: f64| 1.0 - (th - 0.4) * (th - 0.4);
        let samples = [0.0, 0.25, 0.5, 0.75, 1.0].map(top);
        let (tracker, calls) = offered(samples, top, f64::NEG_INFINITY);
        assert!(calls > 0);
        assert!((tracker.best - 1.0).abs() < 1e-14 && (tracker.t - 0.4).abs() < 1e-6, "{tracker:?}");
    }
}
