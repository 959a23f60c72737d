//! The seat car as a switched system ([`SwitchedSystem`]) for the nonlinear runs: the quarter
//! car's corner between the floor and the wheel, the road under the wheel, the seat on its
//! suspension with its end stops (an element of its own: two switches, their events, six
//! tracks), the occupant's links.
//!
//! ```text
//! y = [zs, zu, zt, zo1 … zo4, their velocities],   x = zs − zu,   xs = zt − zs
//! Ms z̈s   = (−Ks x − Fd + Fb) − F_seat                      (the corner's force on the body)
//! Mu z̈u   = (Ks x + Fd − Fb + Ft − Fst)
//! m_t z̈t  = F_seat + Σ links to the seat
//! F_seat   = −k_seat xs − c_seat ẋs + F_stop(−xs − g_c) − F_stop(xs − g_r)
//! ```
//!
//! An occupant of fewer than four moving masses leaves the others' places at rest.

use super::car::SeatCar;
use super::occupant::{Link, Lumped, MAX_MASSES};
use crate::corner::metrics::{CORNER_TRACKS, CornerMotion, corner_track_kinds, corner_track_value};
use crate::corner::suspension::{stop_energy_j, stop_law_n};
use crate::corner::{CORNER_SWITCH_GROUP, CORNER_SWITCHES, Corner, CornerForces};
use crate::road::Road;
use crate::system::channels::{Channel, ChannelDef, Channels};
use crate::system::events::EventKind;
use crate::system::{Layout, SwitchGroup, SwitchedSystem, TrackKind};

/// The degrees of freedom: floor, wheel, seat, four occupant places.
pub const DOF: usize = 3 + MAX_MASSES;

/// The state [positions, velocities].
pub type State = [f64; 2 * DOF];

/// The seat's end stops' events.
pub mod events {
    use crate::system::events::EventKind;

    /// The seat reached its end stop in compression.
    pub const SEAT_STOP_COMPRESSION_CONTACT: EventKind = EventKind::new("seat_stop_compression_contact");
    /// It left it.
    pub const SEAT_STOP_COMPRESSION_RELEASE: EventKind = EventKind::new("seat_stop_compression_release");
    /// The seat reached its end stop in rebound.
    pub const SEAT_STOP_REBOUND_CONTACT: EventKind = EventKind::new("seat_stop_rebound_contact");
    /// It left it.
    pub const SEAT_STOP_REBOUND_RELEASE: EventKind = EventKind::new("seat_stop_rebound_release");

    /// Every kind the seat reports.
    pub const ALL: [EventKind; 4] = [
        SEAT_STOP_COMPRESSION_CONTACT,
        SEAT_STOP_COMPRESSION_RELEASE,
        SEAT_STOP_REBOUND_CONTACT,
        SEAT_STOP_REBOUND_RELEASE,
    ];
}

/// The seat's two switching functions: −xs − g_c (its compression stop engaged while positive)
/// and xs − g_r (its rebound stop), decided after the corner's at a road break.
pub static SEAT_SWITCH_GROUP: SwitchGroup = SwitchGroup {
    name: "seat",
    n: 2,
    event: |i, positive| -> EventKind {
        use events::*;
        match (i, positive) {
            (0, true) => SEAT_STOP_COMPRESSION_CONTACT,
            (0, false) => SEAT_STOP_COMPRESSION_RELEASE,
            (_, true) => SEAT_STOP_REBOUND_CONTACT,
            (_, false) => SEAT_STOP_REBOUND_RELEASE,
        }
    },
    keeps_side_at_zero: |_| false,
    break_rank: |i| CORNER_SWITCHES + i,
};

/// The seat's tracks, from its offset.
#[derive(Debug, Clone, Copy)]
pub enum SeatTrack {
    /// |z̈t|.
    PeakSeatAccel = 0,
    /// |head acceleration|.
    PeakHeadAccel,
    /// −xs.
    Compression,
    /// xs.
    Extension,
    /// |F_stop|.
    PeakStopForce,
    /// The seat's damper and the occupant's links: c ẋ², J/s.
    DampingPower,
}

/// How many tracks the seat has.
pub const SEAT_TRACKS: usize = 6;

/// The seat car with its parameters unpacked, on a road at a speed.
#[derive(Clone)]
pub struct System<'a> {
    car: SeatCar,
    corner: Corner,
    occupant: Lumped,
    /// 1/m of every place (0 for an unused one: it stays at rest).
    inv_mass: [f64; DOF],
    /// The head's place.
    head: usize,
    road: &'a dyn Road,
    speed: f64,
    layout: Layout,
    /// The shortest undamped natural period, s (the step's cap).
    shortest_period_s: f64,
    /// The longest, s (how long a record must run past a settling time).
    longest_period_s: f64,
}

/// The seat car at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Eval {
    /// The corner's forces.
    pub corner: CornerForces,
    /// The seat suspension's force on the seat, N (up positive).
    pub seat_n: f64,
    /// The end stops' part of it, N.
    pub seat_stop_n: f64,
    /// Every place's acceleration, m/s².
    pub accel: [f64; DOF],
    /// The power the seat's damper and the occupant's links dissipate, W.
    pub damping_w: f64,
}

type Def = ChannelDef<SeatCar, Eval, State>;

/// The seat car's output channels: the quarter car's of the floor and the corner, then the
/// seat's, then each of the occupant's moving masses' (only as many as it has:
/// [`Channels::channel_defs`]).
pub static CHANNELS: [Def; 23] = [
    Def::new(Channel::of("z0_m", "Road height z0", "m"), |_, e, _, _| e.corner.z0_m),
    Def::new(Channel::of("zs_m", "Floor displacement zs", "m"), |_, _, y, _| y[0]),
    Def::new(Channel::of("zu_m", "Wheel displacement zu", "m"), |_, _, y, _| y[1]),
    Def::new(Channel::of("zt_m", "Seat displacement zt", "m"), |_, _, y, _| y[2]),
    Def::new(Channel::of("head_m", "Head displacement", "m"), |c, _, y, _| y[head_of(c)]),
    Def::new(Channel::of("sprung_accel_m_s2", "Floor acceleration z̈s", "m/s²"), |_, e, _, _| e.accel[0]),
    Def::new(Channel::of("unsprung_accel_m_s2", "Wheel acceleration z̈u", "m/s²"), |_, e, _, _| e.accel[1]),
    Def::new(Channel::of("seat_accel_m_s2", "Seat acceleration z̈t", "m/s²"), |_, e, _, _| e.accel[2]),
    Def::new(Channel::of("head_accel_m_s2", "Head acceleration", "m/s²"), |c, e, _, _| e.accel[head_of(c)]),
    Def::new(Channel::of("travel_m", "Suspension travel zs − zu", "m"), |_, _, y, _| y[0] - y[1]),
    Def::new(Channel::of("seat_travel_m", "Seat travel zt − zs", "m"), |_, _, y, _| y[2] - y[0]),
    Def::new(Channel::of("damper_force_n", "Damper force F(v)", "N"), |_, e, _, _| e.corner.damper_n),
    Def::new(Channel::of("tire_force_n", "Tire force Ft", "N"), |_, e, _, _| e.corner.tire_n),
    Def::new(Channel::flag("in_contact", "Tire in contact"), |_, e, _, _| f64::from(u8::from(e.corner.tire_n > 0.0))),
    Def::new(Channel::of("stop_force_n", "Stop force", "N"), |_, e, _, _| e.corner.stop_n),
    Def::new(Channel::of("seat_force_n", "Seat suspension force", "N"), |_, e, _, _| e.seat_n),
    Def::new(Channel::of("seat_stop_force_n", "Seat end stop force", "N"), |_, e, _, _| e.seat_stop_n),
    Def::new(Channel::of("damper_velocity_m_s", "Damper velocity żs − żu", "m/s"), |_, e, _, _| {
        e.corner.damper_vel_m_s
    }),
    Def::new(Channel::of("damper_coeff_n_s_per_m", "Damper coefficient acting", "N·s/m"), |_, e, _, _| {
        e.corner.damper_coeff_n_s_per_m
    }),
    Def::at(Channel::of("occupant_0_m", "Occupant mass 1 displacement", "m"), |_, _, y, k| y[3 + k], 0),
    Def::at(Channel::of("occupant_1_m", "Occupant mass 2 displacement", "m"), |_, _, y, k| y[3 + k], 1),
    Def::at(Channel::of("occupant_2_m", "Occupant mass 3 displacement", "m"), |_, _, y, k| y[3 + k], 2),
    Def::at(Channel::of("occupant_3_m", "Occupant mass 4 displacement", "m"), |_, _, y, k| y[3 + k], 3),
];

/// The channels before the occupant's.
const CHANNELS_BEFORE_OCCUPANT: usize = 19;

/// The head's place in the state: the last occupant mass, or the seat for a rigid occupant.
fn head_of(car: &SeatCar) -> usize {
    match car.lumped().n {
        0 => 2,
        n => 3 + n - 1,
    }
}

/// The end stops' force on the seat at travel xs (the compression stop pushes it up, the
/// rebound stop pulls it down), each on its frozen branch when given.
fn seat_stop_n(car: &SeatCar, xs: f64, frozen: Option<[bool; 2]>) -> f64 {
    let s = &car.seat;
    let (kb, kb3) = (s.stop_rate_n_per_m, s.stop_cubic_n_per_m3);
    let side = |gap: Option<f64>, e: f64, i: usize| match gap {
        Some(g) if frozen.map_or(e - g > 0.0, |b| b[i]) => stop_law_n(e - g, kb, kb3),
        _ => 0.0,
    };
    side(s.stop_gap_compression_m, -xs, 0) - side(s.stop_gap_rebound_m, xs, 1)
}

impl<'a> System<'a> {
    /// A seat car on any road at speed V (m/s).
    pub fn new(car: &SeatCar, road: &'a dyn Road, speed_m_per_s: f64) -> Self {
        let mut layout = Layout::new();
        layout.add(Some(&CORNER_SWITCH_GROUP), None, &corner_track_kinds(car.car.suspension.has_stops()));
        let stop = if car.seat.has_stops() { TrackKind::Max } else { TrackKind::Unused };
        use TrackKind::{Integral, Max};
        layout.add(Some(&SEAT_SWITCH_GROUP), None, &[Max, Max, Max, Max, stop, Integral]);
        let occupant = car.lumped();
        let mut inv_mass = [0.0; DOF];
        inv_mass[0] = 1.0 / car.car.sprung_mass_kg;
        inv_mass[1] = 1.0 / car.car.unsprung_mass_kg;
        inv_mass[2] = 1.0 / car.seat_moving_kg();
        for (i, m) in occupant.masses().iter().enumerate() {
            inv_mass[3 + i] = 1.0 / m;
        }
        // The undamped frequencies only (the damped roots are not needed here), the unused
        // places' left out.
        let f: Vec<f64> = crate::modal::undamped(&super::linear::system(car))
            .iter()
            .map(|m| m.omega_rad_s)
            .filter(|w| *w < 0.5 * super::linear::UNUSED_OMEGA_RAD_S)
            .map(|w| w / std::f64::consts::TAU)
            .collect();
        let (lo, hi) = f.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), f| (lo.min(*f), hi.max(*f)));
        Self {
            car: *car,
            corner: Corner::new(car.car.corner(), car.static_tire_load_n()),
            occupant,
            inv_mass,
            head: head_of(car),
            road,
            speed: speed_m_per_s,
            layout,
            shortest_period_s: 1.0 / hi.max(1e-3),
            longest_period_s: 1.0 / lo.max(1e-3),
        }
    }

    /// The car.
    pub fn car(&self) -> &SeatCar {
        &self.car
    }

    /// The longest undamped natural period, s.
    pub fn longest_natural_period_s(&self) -> f64 {
        self.longest_period_s
    }

    /// The force of link `l` on its first mass, and the power its damper dissipates.
    fn link(&self, l: &Link, y: &State) -> (f64, f64) {
        let (a, b) = (3 + l.i, l.j.map_or(2, |j| 3 + j));
        let (d, v) = (y[a] - y[b], y[DOF + a] - y[DOF + b]);
        (-l.k_n_per_m * d - l.c_n_s_per_m * v, l.c_n_s_per_m * v * v)
    }

    /// Stored energy at (t, y), J: kinetic, the corner's springs and tire, the seat's spring
    /// and stops, the occupant's links, and the weight's potential Fst·zu (coordinates from
    /// static equilibrium: every other spring's preload balances a weight).
    pub fn stored_energy(&self, seg: usize, t: f64, y: &State) -> f64 {
        let e = self.eval(seg, t, y, None);
        let kinetic: f64 = (0..DOF)
            .filter(|i| self.inv_mass[*i] > 0.0)
            .map(|i| 0.5 * y[DOF + i] * y[DOF + i] / self.inv_mass[i])
            .sum();
        let s = &self.car.seat;
        let xs = y[2] - y[0];
        let (kb, kb3) = (s.stop_rate_n_per_m, s.stop_cubic_n_per_m3);
        let stops = s.stop_gap_compression_m.map_or(0.0, |g| stop_energy_j(-xs - g, kb, kb3))
            + s.stop_gap_rebound_m.map_or(0.0, |g| stop_energy_j(xs - g, kb, kb3));
        let links: f64 = self
            .occupant
            .links()
            .iter()
            .map(|l| {
                let (a, b) = (3 + l.i, l.j.map_or(2, |j| 3 + j));
                0.5 * l.k_n_per_m * (y[a] - y[b]).powi(2)
            })
            .sum();
        kinetic
            + self.corner.stored_energy_j(&e.corner, y[0] - y[1])
            + 0.5 * s.spring_n_per_m * xs * xs
            + stops
            + links
            + self.corner.static_tire_load_n() * y[1]
    }
}

impl Channels for System<'_> {
    type Ctx = SeatCar;

    fn ctx(&self) -> &SeatCar {
        &self.car
    }

    fn channel_defs(&self) -> &[Def] {
        &CHANNELS[..CHANNELS_BEFORE_OCCUPANT + self.occupant.n]
    }
}

/// The corner's six switches and the seat's two.
const N_SWITCHES: usize = CORNER_SWITCHES + 2;

impl SwitchedSystem for System<'_> {
    type State = State;
    type Branches = [bool; N_SWITCHES];
    type Seg = usize;
    type Eval = Eval;

    fn eval(&self, seg: usize, t: f64, y: &State, frozen: Option<&[bool; N_SWITCHES]>) -> Eval {
        let (z0, slope) = self.road.eval_on(seg, self.speed * t);
        let corner = self.corner.forces(
            (y[0] - y[1], y[DOF] - y[DOF + 1]),
            (y[1], y[DOF + 1]),
            (z0, self.speed * slope),
            frozen.map(|b| &b[..CORNER_SWITCHES]),
        );
        let s = &self.car.seat;
        let (xs, vs) = (y[2] - y[0], y[DOF + 2] - y[DOF]);
        let seat_stop = seat_stop_n(&self.car, xs, frozen.map(|b| [b[CORNER_SWITCHES], b[CORNER_SWITCHES + 1]]));
        let seat = -s.spring_n_per_m * xs - s.damping_n_s_per_m * vs + seat_stop;
        let mut force = [0.0; DOF];
        force[0] = corner.on_body_n - seat;
        force[1] = corner.on_wheel_n;
        force[2] = seat;
        let mut damping = s.damping_n_s_per_m * vs * vs;
        for l in self.occupant.links() {
            let (f, p) = self.link(l, y);
            force[3 + l.i] += f;
            force[l.j.map_or(2, |j| 3 + j)] -= f;
            damping += p;
        }
        let accel: [f64; DOF] = core::array::from_fn(|i| force[i] * self.inv_mass[i]);
        Eval { corner, seat_n: seat, seat_stop_n: seat_stop, accel, damping_w: damping }
    }

    fn derivative(&self, y: &State, e: &Eval) -> State {
        core::array::from_fn(|i| if i < DOF { y[DOF + i] } else { e.accel[i - DOF] })
    }

    fn layout(&self) -> &Layout {
        &self.layout
    }

    fn active_switches(&self) -> [bool; N_SWITCHES] {
        let mut b = [false; N_SWITCHES];
        b[..CORNER_SWITCHES].copy_from_slice(&self.corner.active_switches());
        b[CORNER_SWITCHES] = self.car.seat.stop_gap_compression_m.is_some();
        b[CORNER_SWITCHES + 1] = self.car.seat.stop_gap_rebound_m.is_some();
        b
    }

    fn switches(&self, y: &State, e: &Eval) -> [f64; N_SWITCHES] {
        let mut g = [-1.0; N_SWITCHES];
        g[..CORNER_SWITCHES].copy_from_slice(&self.corner.switches(&e.corner, y[0] - y[1]));
        let xs = y[2] - y[0];
        let s = &self.car.seat;
        g[CORNER_SWITCHES] = s.stop_gap_compression_m.map_or(-1.0, |gc| -xs - gc);
        g[CORNER_SWITCHES + 1] = s.stop_gap_rebound_m.map_or(-1.0, |gr| xs - gr);
        g
    }

    fn start_branches(&self, y: &State, e: &Eval) -> [bool; N_SWITCHES] {
        let g = self.switches(y, e);
        let mut b = [false; N_SWITCHES];
        let corner: [f64; CORNER_SWITCHES] = core::array::from_fn(|i| g[i]);
        b[..CORNER_SWITCHES].copy_from_slice(&self.corner.start_branches(&corner, e.accel[0] - e.accel[1]));
        b[CORNER_SWITCHES] = g[CORNER_SWITCHES] > 0.0;
        b[CORNER_SWITCHES + 1] = g[CORNER_SWITCHES + 1] > 0.0;
        b
    }

    fn break_times(&self) -> Vec<f64> {
        self.road.break_points_m().iter().map(|x| x / self.speed).filter(|t| *t > 0.0).collect()
    }

    fn segment_at(&self, t: f64) -> usize {
        self.road.segment_of(self.speed * t)
    }

    fn max_step_s(&self, duration_s: f64) -> f64 {
        // As the quarter car's: a quarter of the shortest period (the wheel hop, or a stiff
        // occupant link's mode), so that the dense output keeps up with the switch times.
        (duration_s / 20.0).min(0.25 * self.shortest_period_s)
    }

    #[inline]
    fn track_value(&self, y: &State, e: &Eval, k: usize) -> f64 {
        if k < CORNER_TRACKS {
            let motion = CornerMotion {
                body_accel_m_s2: e.accel[0],
                wheel_accel_m_s2: e.accel[1],
                travel_m: y[0] - y[1],
                wheel_vel_m_s: y[DOF + 1],
            };
            return corner_track_value(k, &e.corner, &motion, self.car.car.tire_damping_n_s_per_m);
        }
        let xs = y[2] - y[0];
        match k - CORNER_TRACKS {
            0 => e.accel[2].abs(),
            1 => e.accel[self.head].abs(),
            2 => -xs,
            3 => xs,
            4 => e.seat_stop_n.abs(),
            _ => e.damping_w,
        }
    }

    fn describe(&self) -> String {
        let (c, s) = (&self.car.car, &self.car.seat);
        format!(
            "Ms {} kg, Mu {} kg, Ks {} N/m, Kt {} N/m, Ct {} N·s/m, Cc {} N·s/m, Cr {} N·s/m, seat {} kg on {} N/m and {} N·s/m, occupant {} ({} kg), V {} m/s",
            c.sprung_mass_kg,
            c.unsprung_mass_kg,
            c.spring_rate_n_per_m,
            c.tire_rate_n_per_m,
            c.tire_damping_n_s_per_m,
            c.compression_damping_n_s_per_m,
            c.rebound_damping_n_s_per_m,
            s.mass_kg,
            s.spring_n_per_m,
            s.damping_n_s_per_m,
            self.car.occupant.key(),
            self.car.occupant_kg(),
            self.speed,
        )
    }
}
