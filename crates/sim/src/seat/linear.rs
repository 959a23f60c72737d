//! The seat car's linear form for the frequency, modal and random-road analyses written once:
//! M, C, K over z = [zs, zu, zt, zo1 … zo4] (the floor, the wheel, the seat with what of the
//! occupant is rigid on it, the occupant's moving masses), each damper its mean ((Cc + Cr)/2
//! for the corner), the road at the tire:
//!
//! ```text
//! Ms z̈s = −Ks (zs − zu) − Cs (żs − żu) + k_seat (zt − zs) + c_seat (żt − żs)
//! Mu z̈u =  Ks (zs − zu) + Cs (żs − żu) + Kt (z0 − zu) + Ct (ż0 − żu)
//! m_t z̈t = −k_seat (zt − zs) − c_seat (żt − żs) + Σ links to the seat
//! m_i z̈oi = Σ links on i: −k (zoi − zj) − c (żoi − żj)
//! ```
//!
//! An occupant of fewer than four moving masses leaves the others' places unused: each a unit
//! mass on a spring of its own to nothing else ([`UNUSED_OMEGA_RAD_S`]), far above every mode and
//! driven by nothing, so that one form (seven degrees of freedom) serves every occupant; the
//! modal analysis leaves those places out.

use super::car::SeatCar;
use crate::system::linear::{LinearOutput, LinearSystem};

/// The degrees of freedom: floor, wheel, seat, four occupant masses.
pub const DOF: usize = 7;

/// The natural frequency of an unused place, rad/s (decoupled from the car).
pub const UNUSED_OMEGA_RAD_S: f64 = 1e5;

/// The outputs of the seat car's frequency response, in `SeatCar::system`'s order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SeatOutput {
    /// z̈s, the floor under the seat.
    FloorAccel,
    /// z̈t, the seat.
    SeatAccel,
    /// The head's (the last occupant mass; the seat's for a rigid occupant).
    HeadAccel,
    /// zt − zs.
    SeatTravel,
    /// zs − zu.
    Travel,
    /// The tire's force Kt (z0 − zu) + Ct (ż0 − żu).
    TireForce,
}

impl SeatOutput {
    /// Every output, in order.
    pub const ALL: [SeatOutput; 6] = [
        SeatOutput::FloorAccel,
        SeatOutput::SeatAccel,
        SeatOutput::HeadAccel,
        SeatOutput::SeatTravel,
        SeatOutput::Travel,
        SeatOutput::TireForce,
    ];

    /// Its key.
    pub fn key(self) -> &'static str {
        match self {
            SeatOutput::FloorAccel => "floor_accel",
            SeatOutput::SeatAccel => "seat_accel",
            SeatOutput::HeadAccel => "head_accel",
            SeatOutput::SeatTravel => "seat_travel",
            SeatOutput::Travel => "travel",
            SeatOutput::TireForce => "tire_force",
        }
    }
}

/// The linear seat car with its occupant: M, C, K, the road's input, the outputs.
pub fn system(car: &SeatCar) -> LinearSystem<DOF, 1> {
    assemble::<DOF>(car)
}

/// What runs on the seat car's form over exactly its used places: the analyses (modes,
/// frequency response, random road) take the form of the occupant's size, so that no unused
/// place costs them anything (a rigid occupant's form has three degrees of freedom, not seven).
pub trait OnForm {
    /// What it gives.
    type Out;
    /// Runs on the form `sys` of `D` degrees of freedom.
    fn on<const D: usize>(self, sys: LinearSystem<D, 1>) -> Self::Out;
}

/// Runs `f` on `car`'s form over its used places.
pub fn with_form<F: OnForm>(car: &SeatCar, f: F) -> F::Out {
    match car.lumped().n {
        0 => f.on(assemble::<3>(car)),
        1 => f.on(assemble::<4>(car)),
        2 => f.on(assemble::<5>(car)),
        3 => f.on(assemble::<6>(car)),
        _ => f.on(assemble::<DOF>(car)),
    }
}

/// The seat car's form over its first `D` places (`D` ≥ 3 + the occupant's moving masses: the
/// modal analysis takes exactly those, the others the whole form with its unused places).
pub fn assemble<const D: usize>(car: &SeatCar) -> LinearSystem<D, 1> {
    let c = &car.car;
    let occ = car.lumped();
    let n = occ.n;
    debug_assert!(D >= 3 + n && D <= DOF);
    let mut m = [[0.0; D]; D];
    let mut k = [[0.0; D]; D];
    let mut d = [[0.0; D]; D];
    m[0][0] = c.sprung_mass_kg;
    m[1][1] = c.unsprung_mass_kg;
    m[2][2] = car.seat_moving_kg();
    for i in 0..D - 3 {
        m[3 + i][3 + i] = if i < n { occ.masses_kg[i] } else { 1.0 };
        if i >= n {
            k[3 + i][3 + i] = UNUSED_OMEGA_RAD_S * UNUSED_OMEGA_RAD_S;
        }
    }
    // A spring (or damper) of rate r between degrees of freedom a and b.
    let between = |mat: &mut [[f64; D]; D], a: usize, b: usize, r: f64| {
        mat[a][a] += r;
        mat[b][b] += r;
        mat[a][b] -= r;
        mat[b][a] -= r;
    };
    between(&mut k, 0, 1, c.spring_rate_n_per_m);
    between(&mut d, 0, 1, c.equivalent_damping_n_s_per_m());
    k[1][1] += c.tire_rate_n_per_m;
    d[1][1] += c.tire_damping_n_s_per_m;
    between(&mut k, 0, 2, car.seat.spring_n_per_m);
    between(&mut d, 0, 2, car.seat.damping_n_s_per_m);
    for l in occ.links() {
        let (a, b) = (3 + l.i, l.j.map_or(2, |j| 3 + j));
        between(&mut k, a, b, l.k_n_per_m);
        between(&mut d, a, b, l.c_n_s_per_m);
    }
    let mut b_disp = [[0.0; 1]; D];
    let mut b_vel = [[0.0; 1]; D];
    b_disp[1][0] = c.tire_rate_n_per_m;
    b_vel[1][0] = c.tire_damping_n_s_per_m;
    let head = if n == 0 { 2 } else { 3 + n - 1 };
    let acc = |i: usize, key, label| {
        let mut o = LinearOutput::zero(key, label, "(m/s²)/m");
        o.acc[i] = 1.0;
        o
    };
    let mut seat_travel = LinearOutput::zero("seat_travel", "Seat travel zt − zs", "m/m");
    seat_travel.disp[2] = 1.0;
    seat_travel.disp[0] = -1.0;
    let mut travel = LinearOutput::zero("travel", "Suspension travel zs − zu", "m/m");
    travel.disp[0] = 1.0;
    travel.disp[1] = -1.0;
    let mut tire = LinearOutput::zero("tire_force", "Tire force", "N/m");
    tire.disp[1] = -c.tire_rate_n_per_m;
    tire.vel[1] = -c.tire_damping_n_s_per_m;
    tire.road[0] = c.tire_rate_n_per_m;
    tire.road_vel[0] = c.tire_damping_n_s_per_m;
    LinearSystem {
        m,
        c: d,
        k,
        b_disp,
        b_vel,
        delays_s: [0.0],
        outputs: vec![
            acc(0, "floor_accel", "Floor acceleration z̈s"),
            acc(2, "seat_accel", "Seat acceleration z̈t"),
            acc(head, "head_accel", "Head acceleration"),
            seat_travel,
            travel,
            tire,
        ],
    }
}

#[cfg(test)]
mod tests {
    use nalgebra::{Complex, Matrix4, Vector4};

    use super::*;
    use crate::seat::OccupantKind;

    /// A two-mass chain occupant (the head on the torso on the seat) as a table.
    fn chain_car() -> SeatCar {
        let mut car = SeatCar { occupant: OccupantKind::Table, ..SeatCar::default() };
        let text = r#"{"masses_kg": [40, 6], "links": [[0, -1, 45000, 1000], [1, 0, 90000, 400]], "rigid_kg": 25}"#;
        car.table = crate::seat::Lumped::from_json(text).expect("a table");
        car
    }

    #[test]
    fn the_form_is_the_equations_assembled_by_hand() {
        // Giacomin's body: z = [zs, zu, zt, zo1]; M, C, K written out from the equations above,
        // against the general assembly on its four places.
        let car = SeatCar { occupant: OccupantKind::Giacomin, ..SeatCar::default() };
        let q = &car.car;
        let occ = car.lumped();
        let (m1, k1, c1) = (occ.masses_kg[0], occ.links[0].k_n_per_m, occ.links[0].c_n_s_per_m);
        let (ks, kt, ksb) = (q.spring_rate_n_per_m, q.tire_rate_n_per_m, car.seat.spring_n_per_m);
        let (cs, ct, csb) = (q.equivalent_damping_n_s_per_m(), q.tire_damping_n_s_per_m, car.seat.damping_n_s_per_m);
        let mt = car.seat.mass_kg + occ.rigid_kg;
        let m = Matrix4::from_diagonal(&Vector4::new(q.sprung_mass_kg, q.unsprung_mass_kg, mt, m1));
        let form = |a: f64, t: f64, s: f64, o: f64| {
            Matrix4::new(a + s, -a, -s, 0.0, -a, a + t, 0.0, 0.0, -s, 0.0, s + o, -o, 0.0, 0.0, -o, o)
        };
        let k = form(ks, kt, ksb, k1);
        let c = form(cs, ct, csb, c1);
        let sys = assemble::<4>(&car);
        for i in 0..4 {
            for j in 0..4 {
                assert!((sys.m[i][j] - m[(i, j)]).abs() < 1e-9, "M[{i}][{j}]");
                assert!((sys.k[i][j] - k[(i, j)]).abs() < 1e-6, "K[{i}][{j}]");
                assert!((sys.c[i][j] - c[(i, j)]).abs() < 1e-9, "C[{i}][{j}]");
            }
        }
        // The response at 3 Hz by nalgebra's own solve of (K + iωC − ω²M) Z = (Kt + iωCt) e_zu.
        let w = std::f64::consts::TAU * 3.0;
        let a = k.map(|x| Complex::new(x, 0.0)) + c.map(|x| Complex::new(0.0, w * x))
            - m.map(|x| Complex::new(w * w * x, 0.0));
        let rhs = Vector4::new(
            Complex::new(0.0, 0.0),
            Complex::new(kt, w * ct),
            Complex::new(0.0, 0.0),
            Complex::new(0.0, 0.0),
        );
        let z = a.lu().solve(&rhs).expect("regular");
        let got = crate::frf::dof_response(&sys, w);
        for i in 0..4 {
            assert!((got[i] - z[i]).norm() < 1e-9 * z[i].norm().max(1e-12), "dof {i}: {} vs {}", got[i], z[i]);
        }
    }

    #[test]
    fn a_chain_occupant_links_its_masses_as_its_table_says() {
        // The head (zo2) hangs on the torso (zo1), the torso on the seat: K's coupling terms are
        // the links' rates, and nothing joins the head to the seat.
        let car = chain_car();
        let sys = assemble::<5>(&car);
        assert_eq!(sys.k[2][3], -45_000.0, "seat–torso");
        assert_eq!(sys.k[3][4], -90_000.0, "torso–head");
        assert_eq!(sys.k[2][4], 0.0, "no seat–head link");
        assert_eq!(sys.k[4][4], 90_000.0);
        assert_eq!(sys.c[3][3], 1000.0 + 400.0);
        assert!((sys.m[2][2] - (car.seat.mass_kg + 25.0)).abs() < 1e-12, "the rigid part on the seat");
    }
}
