//! The driver: steps the model with DOP853 ([`crate::ode`]), stops exactly at the road's break
//! points (each step evaluates one road segment only), locates every switch of the law (damper
//! reversal, lift-off and touch-down, knee crossing, stop contact and release: the zeros of
//! [`Model::switches`]) on the dense output (Illinois method) and restarts the step there, so
//! that no step straddles a kink of the right-hand side. Each step is taken with the branches
//! of every piecewise law frozen ([`Model::forces_on`]): the right-hand side the integrator sees
//! is smooth even where a step overshoots a switch, so the error controller does not shrink
//! the steps towards each kink, and the switch is then found on an accurate dense output.
//! Output is the dense output sampled on a uniform grid; the metrics take every step
//! ([`super::metrics`]).

use super::metrics::{MetricsCollector, Samples};
use super::switching::first_crossing;

use super::model::{Forces, Model, N_SWITCHES, Switch};
use super::problem::{MAX_OUTPUT_POINTS, SolverSettings};
use super::response::{BumpResponse, Event, EventKind, TimeSeries};
use crate::error::{SimError, SolverFailure};
use crate::ode::{self, Step};

/// The uniform output grid, filled from the dense output of each accepted step.
struct OutputGrid {
    series: TimeSeries,
    dt: f64,
    n_out: usize,
    duration: f64,
}

impl OutputGrid {
    fn push(&mut self, model: &Model<'_>, seg: usize, t: f64, y: &[f64; 4]) {
        let f = model.forces(seg, t, y);
        let s = &mut self.series;
        s.t_s.push(t);
        s.z0_m.push(f.z0_m);
        s.z0_vel_m_s.push(f.z0_vel_m_s);
        s.zs_m.push(y[0]);
        s.zu_m.push(y[1]);
        s.zs_vel_m_s.push(y[2]);
        s.zu_vel_m_s.push(y[3]);
        s.sprung_accel_m_s2.push(f.sprung_accel_m_s2);
        s.unsprung_accel_m_s2.push(f.unsprung_accel_m_s2);
        s.travel_m.push(y[0] - y[1]);
        s.damper_force_n.push(f.damper_n);
        s.tire_force_n.push(f.tire_n);
        s.in_contact.push(f.tire_n > 0.0);
        s.damper_coeff_n_s_per_m.push(f.damper_coeff_n_s_per_m);
        s.stop_force_n.push(f.stop_n);
    }

    /// Uniform output points in [t0, t1) of the step (and t1 itself on the last step).
    fn take_step(&mut self, model: &Model<'_>, seg: usize, step: &Step<4>, last: bool) {
        loop {
            let i = self.series.t_s.len();
            if i >= self.n_out {
                break;
            }
            let t = if i + 1 == self.n_out { self.duration } else { i as f64 * self.dt };
            if t < step.t1() || (last && t <= step.t1() + 1e-12) {
                let theta = ((t - step.t0) / step.h).clamp(0.0, 1.0);
                self.push(model, seg, t, &step.at(theta));
            } else {
                break;
            }
        }
    }
}

/// Accepted steps between two calls of the progress callback.
const PROGRESS_EVERY_N_STEPS: usize = 512;

/// Runs `model` from state `y0` (static equilibrium at rest: zero) over `duration` seconds;
/// `progress` hears the fraction done every [`PROGRESS_EVERY_N_STEPS`] accepted steps.
pub(super) fn run(
    model: &Model<'_>,
    duration: f64,
    settings: &SolverSettings,
    y0: [f64; 4],
    progress: &mut dyn FnMut(f64),
) -> Result<BumpResponse, SimError> {
    if !(2..=MAX_OUTPUT_POINTS).contains(&settings.n_output_points) {
        return Err(SimError::Setting {
            setting: "n_output_points",
            value: settings.n_output_points.to_string(),
            reason: format!("must be 2 to {MAX_OUTPUT_POINTS}"),
        });
    }
    let model = *model;
    let tol = settings.tol;
    let n_out = settings.n_output_points;
    let failed = |failure: SolverFailure, t_s: f64| SimError::Solver {
        failure,
        t_s,
        inputs: model.describe(duration, settings),
    };
    let mut grid =
        OutputGrid { series: TimeSeries::with_capacity(n_out), dt: duration / (n_out - 1) as f64, n_out, duration };
    let mut metrics = MetricsCollector::new(duration, y0);
    let mut breaks: Vec<f64> = model.break_times().into_iter().filter(|t| *t < duration).collect();
    breaks.sort_unstable_by(f64::total_cmp);
    let mut next_break = 0usize;
    let mut events = Vec::new();
    let mut t = 0.0;
    let mut y = y0;
    let mut seg = model.segment_at(0.0);
    let start = model.forces(seg, t, &y);
    let mut f0 = [y[2], y[3], start.sprung_accel_m_s2, start.unsprung_accel_m_s2];
    // No step longer than a quarter of the wheel-hop period: the error estimate allows longer
    // ones once the wheel has settled, but the dense output (7th order, a power of h behind the
    // step) then falls behind it, and with it the switch times (2.9e-7 s off at duration/20
    // over 2 700 bumps against an rtol 1e-12 run; 2.1e-8 s with this cap, as many attempts).
    let h_max = (duration / 20.0).min(0.25 * model.shortest_natural_period_s());
    let mut h = ode::initial_step(&y, &f0, &tol, h_max);
    let mut skip_start = [false; N_SWITCHES];
    // The switches reversed at once at the current instant (see below).
    let mut reversed_here = [false; N_SWITCHES];
    let (mut n_steps, mut n_rejected) = (0usize, 0usize);
    let active = model.active_switches();
    // The side of zero each switching function is on; v = 0 at rest: the damper's first
    // direction is that of v̇ = z̈s − z̈u.
    let mut positive = model.switches(seg, t, &y).map(|g| g > 0.0);
    positive[Switch::DamperDirection as usize] = f0[2] - f0[3] > 0.0;
    positive[Switch::Contact as usize] = true;
    f0 = model.rhs(seg, t, &y, &positive);
    // The forces at the end of the last accepted step, while on the same segment (the next
    // step's start).
    let mut start_forces: Option<Forces> = None;

    while t < duration {
        if n_steps + n_rejected >= settings.max_steps {
            return Err(failed(SolverFailure::StepBudget { max_steps: settings.max_steps }, t));
        }
        // The next break point after t (sorted: the index only moves forward).
        while next_break < breaks.len() && breaks[next_break] <= t + 1e-14 {
            next_break += 1;
        }
        let t_stop = breaks.get(next_break).copied().unwrap_or(duration).min(duration);
        let mut h_try = h.min(t_stop - t);
        if t + h_try > t_stop - 1e-12 * t_stop.max(1.0) {
            h_try = t_stop - t;
        }
        if h_try.is_nan() || h_try <= 1e-14 * t.max(1.0) {
            return Err(failed(SolverFailure::StepSizeUnderflow { h_s: h_try }, t));
        }
        // A switch that the last step's search missed and that left the function on its other
        // side (a last resort: `first_crossing` looks between and around the samples): change
        // branch here.
        let g_start = match start_forces {
            Some(f) => model.switches_of(&f, &y),
            None => model.switches(seg, t, &y),
        };
        let mut missed = false;
        for i in (0..N_SWITCHES).filter(|&i| active[i] && !skip_start[i]) {
            if g_start[i] != 0.0 && (g_start[i] > 0.0) != positive[i] {
                positive[i] = !positive[i];
                events.push(switch_event(Switch::ALL[i], &positive, t));
                missed = true;
            }
        }
        if missed {
            f0 = model.rhs(seg, t, &y, &positive);
        }
        let branches = positive;
        let mut rhs = |tt: f64, yy: &[f64; 4]| model.rhs(seg, tt, yy, &branches);
        let mut s = ode::step(&mut rhs, t, &y, &f0, h_try, &tol);
        let end_forces = |s: &Step<4>| model.forces(seg, s.t1(), &s.y1);
        if s.err > 1.0 {
            n_rejected += 1;
            h = ode::next_step_size(h_try, s.err).min(h_try);
            continue;
        }
        let h_next = ode::next_step_size(h_try, s.err).min(h_max);

        // Locate the first switch inside the step on its samples and dense output.
        let g_at = |st: &Step<4>, th: f64| model.switches(seg, st.t0 + th * st.h, &st.at(th));
        let mut smp = Samples::of(&model, seg, &s, start_forces, end_forces(&s));
        let samples: [[f64; N_SWITCHES]; 5] = {
            let mut k = 0;
            smp.forces.map(|f| {
                let g = model.switches_of(&f, &smp.ys[k]);
                k += 1;
                g
            })
        };
        let mut first: Option<(usize, f64)> = None;
        for i in (0..N_SWITCHES).filter(|&i| active[i]) {
            // Signed so that the side recorded for it is positive.
            let side = if positive[i] { 1.0 } else { -1.0 };
            let g = |th: f64| side * g_at(&s, th)[i];
            if let Some(root) = first_crossing(samples.map(|g| side * g[i]), skip_start[i], &g)
                && !(reversed_here[i] && root <= 0.0)
                && first.is_none_or(|(_, r)| root < r)
            {
                first = Some((i, root));
            }
        }
        if let Some((i, theta)) = first
            && theta <= 0.0
        {
            // The function leaves its switch to the other side at once: change branch here and
            // step again (once per function and instant: a function held on its switch by both
            // branches stays where it is; counted with the rejected steps, so that the step
            // budget bounds it).
            positive[i] = !positive[i];
            reversed_here[i] = true;
            events.push(switch_event(Switch::ALL[i], &positive, t));
            f0 = model.rhs(seg, t, &y, &positive);
            skip_start[i] = true;
            n_rejected += 1;
            continue;
        }
        reversed_here = [false; N_SWITCHES];
        let mut switched = [false; N_SWITCHES];
        if let Some((i, theta)) = first
            && theta < 1.0
        {
            // Restart exactly at the switch: redo the step up to it.
            s = ode::step(&mut rhs, t, &y, &f0, theta * h_try, &tol);
            smp = Samples::of(&model, seg, &s, start_forces, end_forces(&s));
            switched[i] = true;
        } else if let Some((i, _)) = first {
            switched[i] = true;
        }
        n_steps += 1;
        if n_steps % PROGRESS_EVERY_N_STEPS == 0 {
            progress(s.t1() / duration);
        }
        let reached_end = s.t1() >= duration - 1e-12 * duration.max(1.0);
        grid.take_step(&model, seg, &s, reached_end);
        metrics.take_step(&model, seg, &s, &smp);
        t = if reached_end { duration } else { s.t1() };
        y = s.y1;
        f0 = s.f1;
        start_forces = Some(smp.forces[4]);
        h = h_next;
        skip_start = switched;
        for i in (0..N_SWITCHES).filter(|&i| switched[i]) {
            positive[i] = !positive[i];
            events.push(switch_event(Switch::ALL[i], &positive, t));
            f0 = model.rhs(seg, t, &y, &positive);
        }
        // Crossing a road break point: the road velocity may jump, and with it the tire force.
        if (t - t_stop).abs() <= 1e-12 * t_stop.max(1.0) && t < duration {
            seg = model.segment_at(t + 1e-12 * t.max(1.0));
            start_forces = None;
            let g = model.switches(seg, t, &y);
            // The contact first: a jump of the road velocity acts on the tire directly.
            for which in BREAK_POINT_ORDER.into_iter().filter(|w| active[*w as usize]) {
                let i = which as usize;
                // At v = 0 exactly the damper keeps its direction.
                let undecided = which == Switch::DamperDirection && g[i] == 0.0;
                if (g[i] > 0.0) != positive[i] && !undecided {
                    positive[i] = g[i] > 0.0;
                    events.push(switch_event(which, &positive, t));
                }
            }
            f0 = model.rhs(seg, t, &y, &positive);
            skip_start = [false; N_SWITCHES];
        }
    }

    let (metrics, energy) = metrics.finish(&model, &events, (seg, &y));
    Ok(BumpResponse { series: grid.series, metrics, events, energy, n_steps, n_rejected })
}

/// The order in which the switching functions are checked after a road break point.
const BREAK_POINT_ORDER: [Switch; N_SWITCHES] = [
    Switch::Contact,
    Switch::DamperDirection,
    Switch::ReboundKnee,
    Switch::CompressionKnee,
    Switch::BumpStop,
    Switch::ReboundStop,
];

/// The event of switching function `which` having just changed sides (`positive` is the new
/// side of every function).
fn switch_event(which: Switch, positive: &[bool; N_SWITCHES], t_s: f64) -> Event {
    let now = positive[which as usize];
    let kind = match which {
        Switch::DamperDirection => {
            if now {
                EventKind::ReboundStart
            } else {
                EventKind::CompressionStart
            }
        }
        Switch::Contact => {
            if now {
                EventKind::TouchDown
            } else {
                EventKind::LiftOff
            }
        }
        // v − vk > 0 and v + vk < 0 are the high-speed stages.
        Switch::ReboundKnee => {
            if now {
                EventKind::HighSpeedStart
            } else {
                EventKind::HighSpeedEnd
            }
        }
        Switch::CompressionKnee => {
            if now {
                EventKind::HighSpeedEnd
            } else {
                EventKind::HighSpeedStart
            }
        }
        Switch::BumpStop => {
            if now {
                EventKind::BumpStopContact
            } else {
                EventKind::BumpStopRelease
            }
        }
        Switch::ReboundStop => {
            if now {
                EventKind::ReboundStopContact
            } else {
                EventKind::ReboundStopRelease
            }
        }
    };
    Event { kind, t_s }
}
