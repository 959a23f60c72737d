//! The full car as a switched system ([`SwitchedSystem`]) for the nonlinear runs: the body on
//! four corners ([`crate::corner`], the quarter car's exactly), the anti-roll bars between the
//! two travels of each axle, the left wheels on the left track and the right on the right (a
//! bump under the side the car's [`Side`] names, the other track flat), the rear wheels L/V
//! after the front; its output channels and tracked quantities.
//!
//! ```text
//! y = [z, θ, φ, zu_fl, zu_fr, zu_rl, zu_rr, and their rates]
//! body point p_k = z + x_k θ + y_k φ;  travel x_k = p_k − zu_k
//! F_k   the corner's force on the body (−Ks x − Fd(v) + Fb), and the bar's ∓ (k_arb/t²)(x_L − x_R)
//! M z̈ = Σ F_k,   Iy θ̈ = Σ x_k F_k,   Ix φ̈ = Σ y_k F_k,   Mu_k z̈u_k = −F_k + Ft_k − Fst_k
//! ```

use super::car::{FullCar, Side, Wheel};
use crate::corner::metrics::{CORNER_TRACKS, CornerMotion, corner_track_kinds, corner_track_value};
use crate::corner::{CORNER_SWITCH_GROUP, CORNER_SWITCHES, Corner, CornerForces};
use crate::half_car::Axle;
use crate::road::Road;
use crate::solve::Record;
use crate::system::channels::{Channel, ChannelDef, Channels, Traces};
use crate::system::{Layout, Slot, SwitchedSystem, TrackKind};

/// The state: seven positions and their rates.
pub type State = [f64; 14];

/// The body's tracked quantities, before the corners'.
#[derive(Debug, Clone, Copy)]
pub(crate) enum BodyTrack {
    /// |z̈|.
    PeakHeaveAccel = 0,
    /// |θ̈|.
    PeakPitchAccel,
    /// |φ̈|.
    PeakRollAccel,
    /// |θ|.
    PeakPitch,
    /// |φ|.
    PeakRoll,
    /// z̈².
    HeaveAccelSquared,
}

/// The body's tracks' kinds, in [`BodyTrack`]'s order.
pub(crate) const BODY_TRACKS: [TrackKind; 6] =
    [TrackKind::Max, TrackKind::Max, TrackKind::Max, TrackKind::Max, TrackKind::Max, TrackKind::Integral];

/// The four corners' switches.
const N_SWITCHES: usize = 4 * CORNER_SWITCHES;

/// A road that is flat: the track without the bump.
struct Flat;

impl Road for Flat {
    fn segment_of(&self, _x_m: f64) -> usize {
        0
    }
    fn eval_on(&self, _segment: usize, _x_m: f64) -> (f64, f64) {
        (0.0, 0.0)
    }
    fn break_points_m(&self) -> Vec<f64> {
        Vec::new()
    }
}

static FLAT: Flat = Flat;

/// The full car at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Eval {
    /// Each corner's forces (the bar's not in them).
    pub corners: [CornerForces; 4],
    /// Each corner's bar force on the body, N.
    pub bar_n: [f64; 4],
    /// [z̈, θ̈, φ̈, z̈u_fl, z̈u_fr, z̈u_rl, z̈u_rr].
    pub accel: [f64; 7],
}

type Def = ChannelDef<FullCar, Eval, State>;

fn travel_of(car: &FullCar, y: &State, k: usize) -> f64 {
    let (x, yy) = car.position_m(Wheel::ALL[k]);
    y[0] + x * y[1] + yy * y[2] - y[3 + k]
}

macro_rules! wheel_channels {
    ($k:expr, $s:literal, $l:literal) => {
        [
            Def::at(
                Channel::of(concat!("z0_", $s, "_m"), concat!("Road height under the ", $l, " wheel"), "m"),
                |_, e, _, k| e.corners[k].z0_m,
                $k,
            ),
            Def::at(Channel::of(concat!("zu_", $s, "_m"), concat!("Wheel ", $l), "m"), |_, _, y, k| y[3 + k], $k),
            Def::at(
                Channel::of(concat!("travel_", $s, "_m"), concat!("Suspension travel, ", $l), "m"),
                |c, _, y, k| travel_of(c, y, k),
                $k,
            ),
            Def::at(
                Channel::of(concat!("tire_force_", $s, "_n"), concat!("Tire force, ", $l), "N"),
                |_, e, _, k| e.corners[k].tire_n,
                $k,
            ),
            Def::at(
                Channel::of(concat!("damper_force_", $s, "_n"), concat!("Damper force, ", $l), "N"),
                |_, e, _, k| e.corners[k].damper_n,
                $k,
            ),
            Def::at(
                Channel::of(concat!("stop_force_", $s, "_n"), concat!("Stop force, ", $l), "N"),
                |_, e, _, k| e.corners[k].stop_n,
                $k,
            ),
            Def::at(
                Channel::of(concat!("bar_force_", $s, "_n"), concat!("Anti-roll bar force on the body, ", $l), "N"),
                |_, e, _, k| e.bar_n[k],
                $k,
            ),
            Def::at(
                Channel::flag(concat!("in_contact_", $s), concat!("Tire in contact, ", $l)),
                |_, e, _, k| f64::from(u8::from(e.corners[k].tire_n > 0.0)),
                $k,
            ),
        ]
    };
}

const BODY_CHANNELS: [Def; 9] = [
    Def::new(Channel::of("heave_m", "Heave z", "m"), |_, _, y, _| y[0]),
    Def::new(Channel::of("pitch_rad", "Pitch θ (nose up)", "rad"), |_, _, y, _| y[1]),
    Def::new(Channel::of("roll_rad", "Roll φ (left side up)", "rad"), |_, _, y, _| y[2]),
    Def::new(Channel::of("heave_vel_m_s", "Heave velocity ż", "m/s"), |_, _, y, _| y[7]),
    Def::new(Channel::of("pitch_vel_rad_s", "Pitch rate θ̇", "rad/s"), |_, _, y, _| y[8]),
    Def::new(Channel::of("roll_vel_rad_s", "Roll rate φ̇", "rad/s"), |_, _, y, _| y[9]),
    Def::new(Channel::of("heave_accel_m_s2", "Heave acceleration z̈", "m/s²"), |_, e, _, _| e.accel[0]),
    Def::new(Channel::of("pitch_accel_rad_s2", "Pitch acceleration θ̈", "rad/s²"), |_, e, _, _| e.accel[1]),
    Def::new(Channel::of("roll_accel_rad_s2", "Roll acceleration φ̈", "rad/s²"), |_, e, _, _| e.accel[2]),
];

/// The full car's output channels: CSV columns after `t_s`, JSON keys of `series`.
pub static CHANNELS: std::sync::LazyLock<Vec<Def>> = std::sync::LazyLock::new(|| {
    let mut all: Vec<Def> = BODY_CHANNELS.into_iter().collect();
    all.extend(wheel_channels!(0, "fl", "front left"));
    all.extend(wheel_channels!(1, "fr", "front right"));
    all.extend(wheel_channels!(2, "rl", "rear left"));
    all.extend(wheel_channels!(3, "rr", "rear right"));
    all
});

/// The nonlinear full car, on a road at a speed.
#[derive(Clone)]
pub struct System<'a> {
    car: FullCar,
    corners: [Corner; 4],
    /// Each wheel's body point (x, y).
    points: [(f64, f64); 4],
    /// 1/M, 1/Iy, 1/Ix, 1/Mu_k.
    inv_mass: [f64; 7],
    /// Each axle's bar rate k_arb/t², N/m (front, rear).
    bar: [f64; 2],
    /// The road under each wheel.
    roads: [&'a dyn Road; 4],
    /// Where the road is, in words (a failed run's message): `bump under left`, `two tracks`.
    under: &'static str,
    speed: f64,
    /// (longest, shortest) undamped natural period, s.
    periods: (f64, f64),
    layout: Layout,
    corner_slots: [Slot; 4],
}

impl<'a> System<'a> {
    /// The full car with `road` under the side its `side` names (the other flat), at speed V.
    pub fn new(car: &FullCar, road: &'a dyn Road, speed_m_per_s: f64) -> Self {
        let flat: &'a dyn Road = &FLAT;
        let roads = Wheel::ALL.map(|w| if car.side.meets(w.is_left()) { road } else { flat });
        let under = match car.side {
            Side::Both => "bump under both",
            Side::Left => "bump under left",
            Side::Right => "bump under right",
        };
        Self::with_roads(car, (roads, under), speed_m_per_s)
    }

    /// The full car on two tracks, `left` under its left wheels and `right` under its right ones
    /// (its `side` not read), at speed V.
    pub fn on_tracks(car: &FullCar, (left, right): (&'a dyn Road, &'a dyn Road), speed_m_per_s: f64) -> Self {
        Self::with_roads(car, (Wheel::ALL.map(|w| if w.is_left() { left } else { right }), "two tracks"), speed_m_per_s)
    }

    /// The full car with `roads[k]` under wheel k (FL, FR, RL, RR), at speed V.
    fn with_roads(car: &FullCar, (roads, under): ([&'a dyn Road; 4], &'static str), speed_m_per_s: f64) -> Self {
        // The undamped modes only (the periods bound the step): not the damped roots, the names or
        // the warp stiffness, which a run does not need.
        let linear = super::linear::frf_system(car, 10.0, super::linear::Input::InPhase, (0.0, 0.0));
        let omegas: Vec<f64> = crate::modal::undamped(&linear).iter().map(|m| m.omega_rad_s).collect();
        let (lo, hi) = omegas.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), w| (lo.min(*w), hi.max(*w)));
        let tau = std::f64::consts::TAU;
        let mut layout = Layout::new();
        layout.add(None, None, &BODY_TRACKS);
        let corner_slots = Wheel::ALL.map(|w| {
            let kinds = corner_track_kinds(car.wheel(w).suspension.has_stops());
            layout.add(Some(&CORNER_SWITCH_GROUP), Some(w.index() as u8), &kinds)
        });
        Self {
            car: *car,
            corners: Wheel::ALL.map(|w| Corner::new(*car.wheel(w), car.static_tire_load_n(w.axle()))),
            points: Wheel::ALL.map(|w| car.position_m(w)),
            inv_mass: [
                1.0 / car.mass_kg,
                1.0 / car.pitch_inertia_kg_m2,
                1.0 / car.roll_inertia_kg_m2,
                1.0 / car.front.unsprung_mass_kg,
                1.0 / car.front.unsprung_mass_kg,
                1.0 / car.rear.unsprung_mass_kg,
                1.0 / car.rear.unsprung_mass_kg,
            ],
            bar: [car.arb_link_n_per_m(Axle::Front), car.arb_link_n_per_m(Axle::Rear)],
            roads,
            under,
            speed: speed_m_per_s,
            periods: (tau / lo.max(1e-9), tau / hi.max(1e-9)),
            layout,
            corner_slots,
        }
    }

    /// The car.
    pub fn car(&self) -> &FullCar {
        &self.car
    }

    /// The longest undamped natural period, s.
    pub fn longest_natural_period_s(&self) -> f64 {
        self.periods.0
    }

    /// Where wheel `w`'s corner tracks start.
    pub(crate) fn corner_offset(&self, w: Wheel) -> usize {
        self.corner_slots[w.index()].tracks.start
    }

    /// Travel x and its rate of corner `k`.
    fn travel(&self, k: usize, y: &State) -> (f64, f64) {
        let (x, yy) = self.points[k];
        (y[0] + x * y[1] + yy * y[2] - y[3 + k], y[7] + x * y[8] + yy * y[9] - y[10 + k])
    }

    /// The body point's acceleration above corner `k`.
    fn point_accel(&self, k: usize, e: &Eval) -> f64 {
        let (x, yy) = self.points[k];
        e.accel[0] + x * e.accel[1] + yy * e.accel[2]
    }

    /// The road distance under each wheel at t: V t front, V t − L rear.
    fn road_x(&self, t: f64) -> [f64; 4] {
        let x = self.speed * t;
        let r = x - self.car.wheelbase_m();
        [x, x, r, r]
    }

    /// The state at t = 0: static equilibrium, or the springs and tires at their free length.
    pub fn start_state(&self, start: crate::bump_test::StartState) -> State {
        match start {
            crate::bump_test::StartState::StaticEquilibrium => [0.0; 14],
            crate::bump_test::StartState::UnloadedSprings => {
                let c = &self.car;
                let g = crate::params::GRAVITY_M_PER_S2;
                let wheel = |axle: Axle| c.static_tire_load_n(axle) / c.corner(axle).tire_rate_n_per_m;
                let point =
                    |axle: Axle| wheel(axle) + c.wheel_body_mass_kg(axle) * g / c.corner(axle).spring_rate_n_per_m;
                let (pf, pr) = (point(Axle::Front), point(Axle::Rear));
                let l = c.wheelbase_m();
                let (wf, wr) = (wheel(Axle::Front), wheel(Axle::Rear));
                let mut y = [0.0; 14];
                y[0] = (c.cg_to_rear_m * pf + c.cg_to_front_m * pr) / l;
                y[1] = (pf - pr) / l;
                y[3..7].copy_from_slice(&[wf, wf, wr, wr]);
                y
            }
        }
    }

    /// Stored energy at (t, y) on segment `seg`, J: kinetic, the corners' springs and tires,
    /// the bars, each wheel's weight potential.
    pub fn stored_energy(&self, seg: [usize; 4], t: f64, y: &State) -> f64 {
        let e = self.eval(seg, t, y, None);
        let c = &self.car;
        let masses = [
            c.mass_kg,
            c.pitch_inertia_kg_m2,
            c.roll_inertia_kg_m2,
            c.front.unsprung_mass_kg,
            c.front.unsprung_mass_kg,
            c.rear.unsprung_mass_kg,
            c.rear.unsprung_mass_kg,
        ];
        let kinetic: f64 = (0..7).map(|i| 0.5 * masses[i] * y[7 + i] * y[7 + i]).sum();
        let corners: f64 = (0..4)
            .map(|k| {
                self.corners[k].stored_energy_j(&e.corners[k], self.travel(k, y).0)
                    + self.corners[k].static_tire_load_n() * y[3 + k]
            })
            .sum();
        let bars: f64 = (0..2)
            .map(|a| {
                let d = self.travel(2 * a, y).0 - self.travel(2 * a + 1, y).0;
                0.5 * self.bar[a] * d * d
            })
            .sum();
        kinetic + corners + bars
    }

    /// Every channel over a record.
    pub fn traces(&self, record: &Record<State, [usize; 4]>) -> Traces {
        Traces::all(self, record)
    }
}

impl Channels for System<'_> {
    type Ctx = FullCar;

    fn ctx(&self) -> &FullCar {
        &self.car
    }

    fn channel_defs(&self) -> &[Def] {
        &CHANNELS
    }
}

impl SwitchedSystem for System<'_> {
    type State = State;
    type Branches = [bool; N_SWITCHES];
    type Seg = [usize; 4];
    type Eval = Eval;

    fn eval(&self, seg: [usize; 4], t: f64, y: &State, frozen: Option<&[bool; N_SWITCHES]>) -> Eval {
        let xs = self.road_x(t);
        let corners: [CornerForces; 4] = core::array::from_fn(|k| {
            let (z0, slope) = self.roads[k].eval_on(seg[k], xs[k]);
            self.corners[k].forces(
                self.travel(k, y),
                (y[3 + k], y[10 + k]),
                (z0, self.speed * slope),
                frozen.map(|b| &b[CORNER_SWITCHES * k..CORNER_SWITCHES * (k + 1)]),
            )
        });
        let mut bar_n = [0.0; 4];
        for a in 0..2 {
            let f = self.bar[a] * (self.travel(2 * a, y).0 - self.travel(2 * a + 1, y).0);
            bar_n[2 * a] = -f;
            bar_n[2 * a + 1] = f;
        }
        let im = &self.inv_mass;
        let (mut fz, mut mth, mut mph) = (0.0, 0.0, 0.0);
        let mut accel = [0.0; 7];
        for k in 0..4 {
            let f = corners[k].on_body_n + bar_n[k];
            let (x, yy) = self.points[k];
            fz += f;
            mth += x * f;
            mph += yy * f;
            accel[3 + k] = (corners[k].on_wheel_n - bar_n[k]) * im[3 + k];
        }
        accel[0] = fz * im[0];
        accel[1] = mth * im[1];
        accel[2] = mph * im[2];
        Eval { corners, bar_n, accel }
    }

    fn derivative(&self, y: &State, e: &Eval) -> State {
        let mut d = [0.0; 14];
        d[..7].copy_from_slice(&y[7..]);
        d[7..].copy_from_slice(&e.accel);
        d
    }

    fn layout(&self) -> &Layout {
        &self.layout
    }

    fn active_switches(&self) -> [bool; N_SWITCHES] {
        let mut b = [false; N_SWITCHES];
        for k in 0..4 {
            b[self.corner_slots[k].switches.clone()].copy_from_slice(&self.corners[k].active_switches());
        }
        b
    }

    fn switches(&self, y: &State, e: &Eval) -> [f64; N_SWITCHES] {
        let mut g = [-1.0; N_SWITCHES];
        for k in 0..4 {
            g[self.corner_slots[k].switches.clone()]
                .copy_from_slice(&self.corners[k].switches(&e.corners[k], self.travel(k, y).0));
        }
        g
    }

    fn start_branches(&self, y: &State, e: &Eval) -> [bool; N_SWITCHES] {
        let mut b = [false; N_SWITCHES];
        for k in 0..4 {
            let g = self.corners[k].switches(&e.corners[k], self.travel(k, y).0);
            let v_dot = self.point_accel(k, e) - e.accel[3 + k];
            b[self.corner_slots[k].switches.clone()].copy_from_slice(&self.corners[k].start_branches(&g, v_dot));
        }
        b
    }

    fn break_times(&self) -> Vec<f64> {
        let l = self.car.wheelbase_m();
        let mut t: Vec<f64> = Vec::new();
        for (k, road) in self.roads.iter().enumerate() {
            let lag = if k < 2 { 0.0 } else { l };
            t.extend(road.break_points_m().iter().map(|x| (x + lag) / self.speed).filter(|t| *t > 0.0));
        }
        t.sort_by(f64::total_cmp);
        t.dedup();
        t
    }

    fn segment_at(&self, t: f64) -> [usize; 4] {
        let xs = self.road_x(t);
        core::array::from_fn(|k| self.roads[k].segment_of(xs[k]))
    }

    fn max_step_s(&self, duration_s: f64) -> f64 {
        (duration_s / 20.0).min(0.25 * self.periods.1)
    }

    #[inline]
    fn track_value(&self, y: &State, e: &Eval, k: usize) -> f64 {
        const BODY: usize = BODY_TRACKS.len();
        if k < BODY {
            return match k {
                0 => e.accel[0].abs(),
                1 => e.accel[1].abs(),
                2 => e.accel[2].abs(),
                3 => y[1].abs(),
                4 => y[2].abs(),
                _ => e.accel[0] * e.accel[0],
            };
        }
        let c = ((k - BODY) / CORNER_TRACKS).min(3);
        let motion = CornerMotion {
            body_accel_m_s2: self.point_accel(c, e),
            wheel_accel_m_s2: e.accel[3 + c],
            travel_m: self.travel(c, y).0,
            wheel_vel_m_s: y[10 + c],
        };
        let ct = self.corners[c].spec().tire_damping_n_s_per_m;
        corner_track_value((k - BODY) % CORNER_TRACKS, &e.corners[c], &motion, ct)
    }

    fn describe(&self) -> String {
        let params: Vec<String> = self.car.active_params().iter().map(|(k, v)| format!("{k} {v}")).collect();
        format!("full car: {}, {}, V {} m/s", params.join(", "), self.under, self.speed)
    }
}
