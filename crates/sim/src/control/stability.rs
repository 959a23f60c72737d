//! Whether a linear law's closed loop is stable: the poles of the controlled quarter car (the
//! roots of det(M s² + (C + Cu) s + (K + Ku)), every law's force linear in the state,
//! [`super::linear`]), found by the seam's modal analysis ([`crate::modal::modes`], which takes a
//! non-symmetric K and C). A loop with a pole at Re s ≥ 0 has no steady response: its RMS on a
//! random road is refused ([`check_stable`]), its bump run grows without bound.
//!
//! The ideal groundhook u = c_g·żu between the masses feeds the wheel's velocity to the body:
//! past c_g ≈ 4.45 kN·s/m on the report car the body mode's pair crosses into the right
//! half-plane, as a lecturer's recomputation found (Re s = +0.808 s⁻¹ at 10 kN·s/m from the
//! characteristic polynomial; the lecturer's note said +0.74).

use serde::{Deserialize, Serialize};

use super::{Control, linear};
use crate::error::SimError;
use crate::quarter_car::LinearModel;
use crate::system::linear::LinearSystem;

/// The closed loop's poles.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ClosedLoop {
    /// Whether every pole has Re s < 0.
    pub stable: bool,
    /// The largest real part, 1/s (≥ 0: unstable).
    pub max_real_per_s: f64,
    /// Every pole (Re, Im), 1/s: each oscillating pair's two members, then the real roots.
    pub poles: Vec<(f64, f64)>,
}

/// The poles of `control` on the car `lin`.
pub fn closed_loop(lin: &LinearModel, control: &Control) -> Result<ClosedLoop, SimError> {
    Ok(poles_of(&linear::system(lin, &linear::force(lin, control)?)))
}

/// The poles of a linear system (the roots of det(M s² + C s + K)), by the seam's modal
/// analysis.
pub fn poles_of<const D: usize, const R: usize>(sys: &LinearSystem<D, R>) -> ClosedLoop {
    let modes = crate::modal::modes(sys);
    let mut poles: Vec<(f64, f64)> =
        modes.damped.iter().flat_map(|r| [(r.lambda.0, r.lambda.1), (r.lambda.0, -r.lambda.1)]).collect();
    poles.extend(modes.real_roots_per_s.iter().map(|r| (*r, 0.0)));
    let max_real_per_s = poles.iter().map(|p| p.0).fold(f64::NEG_INFINITY, f64::max);
    ClosedLoop { stable: max_real_per_s < 0.0, max_real_per_s, poles }
}

/// A corner's place in a model's coordinates q, for a force between its body point and its
/// wheel: `body` the row that gives the body point's height, `wheel` the wheel's.
pub struct CornerRows<const D: usize> {
    /// zs of the corner = body·q.
    pub body: [f64; D],
    /// zu of the corner = wheel·q.
    pub wheel: [f64; D],
}

/// Closes the loop of a law's force at each corner of `sys`: u = disp·[zs, zu] + vel·[żs, żu]
/// (the road's term drives, it does not feed back), up on the body point and down on the wheel,
/// so K gains −(body − wheel)ᵀ(disp₀·body + disp₁·wheel) and C likewise with vel.
pub fn with_corner_forces<const D: usize, const R: usize>(
    sys: &mut LinearSystem<D, R>,
    corners: &[(CornerRows<D>, crate::corner::actuator::ControlForce)],
) {
    for (rows, u) in corners {
        for i in 0..D {
            let t = rows.body[i] - rows.wheel[i];
            for j in 0..D {
                sys.k[i][j] -= t * (u.disp[0] * rows.body[j] + u.disp[1] * rows.wheel[j]);
                sys.c[i][j] -= t * (u.vel[0] * rows.body[j] + u.vel[1] * rows.wheel[j]);
            }
        }
    }
}

/// `Ok` where the closed loop of `control` on `lin` is stable, else an error naming the law,
/// its coefficients and the largest real part (the CLI's exit code 2; the page says it where
/// the RMS would be).
pub fn check_stable(lin: &LinearModel, control: &Control) -> Result<ClosedLoop, SimError> {
    let cl = closed_loop(lin, control)?;
    if cl.stable {
        return Ok(cl);
    }
    let params: Vec<String> = control.active_params().iter().map(|(p, v)| format!("{} {v}", p.spec().key)).collect();
    Err(SimError::Unstable { law: control.law.key(), params: params.join(", "), max_real_per_s: cl.max_real_per_s })
}

/// Values a root locus runs over (the page's pole plot, `qcar plot poles`, the JSON's `locus`).
pub const LOCUS_POINTS: usize = 40;

/// A law's root locus: its closed loop's poles as the coefficient its trade-off front sweeps
/// runs over that front's range ([`super::tradeoff::swept`]), the other coefficients as set.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Locus {
    /// The swept coefficient's key.
    pub swept: &'static str,
    /// Its values, in sweep order.
    pub values: Vec<f64>,
    /// Each branch: the poles on or above the real axis (Re, Im), 1/s, one per value from the
    /// value it starts at (`first`), followed by nearness from one value to the next; where the
    /// count of such poles changes (a pair becoming two real roots) every branch ends there and
    /// new ones start.
    pub branches: Vec<LocusBranch>,
    /// The swept values whose closed loop is unstable.
    pub unstable: Vec<f64>,
}

/// One branch of a [`Locus`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LocusBranch {
    /// The index of the value it starts at.
    pub first: usize,
    /// Its poles (Re, Im), 1/s.
    pub poles: Vec<(f64, f64)>,
}

/// The root locus of `control`'s law on `lin` over `n` values (2 to 100) of its swept
/// coefficient; `None` for the passive car and the semi-active laws (no linear law to sweep).
/// A design that cannot be made (an LQR without a stabilising solution) is skipped.
pub fn locus(lin: &LinearModel, control: &Control, n: usize) -> Option<Locus> {
    let (param, values) = super::tradeoff::swept(control.law, n)?;
    let mut out = Locus { swept: param.spec().key, values: Vec::new(), branches: Vec::new(), unstable: Vec::new() };
    // The branches still growing: their index in `out.branches`.
    let mut open: Vec<usize> = Vec::new();
    for v in values {
        let mut c = *control;
        c.values[param as usize] = v;
        let Ok(cl) = closed_loop(lin, &c) else { continue };
        let k = out.values.len();
        out.values.push(v);
        if !cl.stable {
            out.unstable.push(v);
        }
        let upper: Vec<(f64, f64)> = cl.poles.iter().copied().filter(|p| p.1 >= 0.0).collect();
        let scale = |p: (f64, f64)| p.0.hypot(p.1).max(1.0);
        let mut next_open = Vec::new();
        let mut taken = vec![false; upper.len()];
        // Each open branch (same count of poles only) takes its nearest new pole, in turn.
        if upper.len() == open.len() {
            for &b in &open {
                let last = *out.branches[b].poles.last().expect("a branch has a pole");
                let nearest = (0..upper.len())
                    .filter(|&i| !taken[i])
                    .min_by(|&i, &j| {
                        let d = |q: (f64, f64)| (q.0 - last.0).hypot(q.1 - last.1) / scale(last);
                        d(upper[i]).total_cmp(&d(upper[j]))
                    })
                    .expect("as many poles as branches");
                taken[nearest] = true;
                out.branches[b].poles.push(upper[nearest]);
                next_open.push(b);
            }
        } else {
            for (i, p) in upper.iter().enumerate() {
                taken[i] = true;
                out.branches.push(LocusBranch { first: k, poles: vec![*p] });
                next_open.push(out.branches.len() - 1);
            }
        }
        open = next_open;
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::{ControlParam, Law};
    use crate::quarter_car::QuarterCar;

    fn groundhook(c: f64) -> ClosedLoop {
        let mut control = Control::with_law(Law::GroundhookIdeal);
        control.set(ControlParam::CGround, c).expect("in range");
        closed_loop(&LinearModel::from_car(&QuarterCar::report_car()), &control).expect("a linear law")
    }

    #[test]
    fn the_groundhooks_locus_crosses_into_the_right_half_plane_where_its_loop_goes_unstable() {
        let lin = LinearModel::from_car(&QuarterCar::report_car());
        let l = locus(&lin, &Control::with_law(Law::GroundhookIdeal), 60).expect("a linear law");
        assert_eq!((l.swept, l.values.len()), ("c-ground", 60));
        // Every value's poles are on the branches, and each branch follows its pole: the same
        // poles as the closed loop at that value, the body's branch crossing Re s = 0 between
        // 4.45 and 4.46 kN·s/m (the crossing found above).
        for (k, v) in l.values.iter().enumerate() {
            let mut c = Control::with_law(Law::GroundhookIdeal);
            c.set(ControlParam::CGround, *v).expect("in range");
            let cl = closed_loop(&lin, &c).expect("a linear law");
            let on: Vec<(f64, f64)> = l
                .branches
                .iter()
                .filter(|b| (b.first..b.first + b.poles.len()).contains(&k))
                .map(|b| b.poles[k - b.first])
                .collect();
            let upper = cl.poles.iter().filter(|p| p.1 >= 0.0).count();
            assert_eq!(on.len(), upper, "at {v}");
            assert!(on.iter().all(|p| cl.poles.contains(p)), "at {v}");
            assert_eq!(l.unstable.contains(v), !cl.stable);
        }
        // A branch follows one pole: no step along it as long as the gap to the nearest other
        // branch's pole at the same value (a swapped branch would jump across it).
        for (i, b) in l.branches.iter().enumerate() {
            for (k, w) in b.poles.windows(2).enumerate() {
                let step = (w[1].0 - w[0].0).hypot(w[1].1 - w[0].1);
                let value = b.first + k + 1;
                let gap = l
                    .branches
                    .iter()
                    .enumerate()
                    .filter(|(j, o)| *j != i && (o.first..o.first + o.poles.len()).contains(&value))
                    .map(|(_, o)| {
                        let q = o.poles[value - o.first];
                        (q.0 - w[1].0).hypot(q.1 - w[1].1)
                    })
                    .fold(f64::INFINITY, f64::min);
                assert!(step < gap, "branch {i} at value {value}: a step of {step} past a pole {gap} away");
            }
        }
        let body = l.branches.iter().find(|b| b.poles.iter().any(|p| p.0 > 0.0)).expect("a branch crosses");
        let crossing = body.poles.windows(2).position(|w| w[0].0 < 0.0 && w[1].0 >= 0.0).expect("it crosses");
        let (before, after) = (l.values[body.first + crossing], l.values[body.first + crossing + 1]);
        assert!(before < 4455.0 && 4455.0 < after, "{before}..{after}");
        // Its poles stay near the body's frequency (the wheel's branch near the wheel's).
        assert!(body.poles.iter().all(|p| p.1 < 20.0), "{:?}", body.poles);
        // No locus for the passive car nor a semi-active damper.
        assert!(locus(&lin, &Control::passive(), 60).is_none());
        assert!(locus(&lin, &Control::with_law(Law::Skyhook), 60).is_none());
    }

    #[test]
    fn the_ideal_groundhook_goes_unstable_where_the_lecturer_found() {
        // The crossing at c_g ≈ 4.45 kN·s/m, the lecturer's (between 4.45 and 4.46: 4455.06
        // by bisection on numpy's eigenvalues of the state matrix). At 10 kN·s/m the body
        // pair is at +0.80813 ± 8.24450i s⁻¹: the roots of the characteristic polynomial
        // det(M s² + C s + K) written out by hand (numpy.roots, and numpy.linalg.eigvals of
        // the state matrix, agree to 1e-12); the lecturer's note said +0.74, which neither
        // reproduces. Half a unit of the fifth digit.
        let at_10k = groundhook(10_000.0);
        assert!(!at_10k.stable && (at_10k.max_real_per_s - 0.80813).abs() <= 5e-6, "{}", at_10k.max_real_per_s);
        let body = at_10k.poles.iter().find(|p| p.0 > 0.0 && p.1 > 0.0).expect("the body pair");
        assert!((body.1 - 8.24450).abs() <= 5e-6, "{body:?}");
        assert!(groundhook(4450.0).stable && !groundhook(4460.0).stable);
        assert_eq!(at_10k.poles.len(), 4, "four poles of the two-mass car");
        // The default groundhook (1500) is stable, as every default law is.
        let lin = LinearModel::from_car(&QuarterCar::report_car());
        for law in Law::LINEAR {
            let cl = closed_loop(&lin, &Control::with_law(law)).expect("a linear law");
            assert!(cl.stable, "{law:?}: {}", cl.max_real_per_s);
        }
        // The passive car's poles are its damped modes' (the same eigenvalues, both members).
        let passive = closed_loop(&lin, &Control::passive()).expect("passive");
        let modal = crate::quarter_car::analyse(&lin);
        for m in &modal.damped {
            assert!(
                passive
                    .poles
                    .iter()
                    .any(|p| (p.0 - m.eigenvalue_re).abs() < 1e-9 && (p.1 - m.eigenvalue_im).abs() < 1e-9)
            );
        }
        // Refused with its numbers named.
        let mut unstable = Control::with_law(Law::GroundhookIdeal);
        unstable.set(ControlParam::CGround, 10_000.0).expect("in range");
        let e = check_stable(&lin, &unstable).expect_err("unstable");
        assert!(e.to_string().contains("unstable") && e.to_string().contains("+0.808"), "{e}");
    }
}
