//! The occupant on the seat: rigid (its mass added to the seat's: the head moves with the seat),
//! a one-mass seated body scaled to a body mass (Giacomin's allometric fit), or lumped masses and
//! the spring–damper links between them from a table (`--occupant-file`: JSON
//! `{"masses_kg": [...], "links": [[i, j, k_N_per_m, c_N_s_per_m], ...]}`, j = −1 the seat).
//! The head is the last mass.
//!
//! Giacomin (2007)'s fit, as the MIT-licensed GRAVI-SH evaluator (UFMG, DOI
//! 10.5281/zenodo.24045956, `iso26315/references.py`) gives it, M the body mass in kg (fitted
//! over 6–108 kg): m1 = 0.6949 M^1.0485 on k1 = 6701.58 M^0.47 N/m and c1 = 63.45 M^0.74 N·s/m
//! from the seat; the rest of the body, M − m1, is taken as rigid on the seat (this app's
//! reading: the source does not say). Boileau & Rakheja's and Wan & Schimmels' four-mass
//! bodies are not offered: their parameters could not be checked against the papers here
//! (docs/model.md); a file gives any lumped model.

use serde::{Deserialize, Serialize};

/// At most this many occupant masses (the seat model's size: state 2·(3 + 4)).
pub const MAX_MASSES: usize = 4;

/// At most this many links.
pub const MAX_LINKS: usize = 8;

/// The occupant models offered by name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum OccupantKind {
    /// A rigid body on the seat.
    Rigid,
    /// One moving mass scaled to the body mass (Giacomin 2007's allometric fit).
    Giacomin,
    /// Masses and links from a table (a file).
    Table,
}

impl OccupantKind {
    /// The kinds a name can choose (`Table` comes from a file).
    pub const NAMED: [OccupantKind; 2] = [OccupantKind::Rigid, OccupantKind::Giacomin];

    /// Its key (`--occupant`, `occupant=`).
    pub fn key(self) -> &'static str {
        match self {
            OccupantKind::Rigid => "rigid",
            OccupantKind::Giacomin => "giacomin",
            OccupantKind::Table => "file",
        }
    }

    /// The kind of a key.
    pub fn from_key(key: &str) -> Option<OccupantKind> {
        [OccupantKind::Rigid, OccupantKind::Giacomin, OccupantKind::Table].into_iter().find(|k| k.key() == key)
    }

    /// In words.
    pub fn label(self) -> &'static str {
        match self {
            OccupantKind::Rigid => "rigid occupant",
            OccupantKind::Giacomin => "one-mass seated body (Giacomin 2007)",
            OccupantKind::Table => "lumped body from a table",
        }
    }
}

/// A link between two occupant masses, or a mass and the seat.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Link {
    /// One end: an occupant mass's index.
    pub i: usize,
    /// The other: an occupant mass's index, or `None` for the seat.
    pub j: Option<usize>,
    /// Its stiffness, N/m.
    pub k_n_per_m: f64,
    /// Its damping, N·s/m.
    pub c_n_s_per_m: f64,
}

/// The occupant's lumped model: the mass rigid on the seat and the moving masses with their links.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Lumped {
    /// The mass that moves with the seat, kg.
    pub rigid_kg: f64,
    /// The moving masses, kg (the first `n`).
    pub masses_kg: [f64; MAX_MASSES],
    /// How many moving masses.
    pub n: usize,
    /// The links (the first `n_links`).
    pub links: [Link; MAX_LINKS],
    /// How many links.
    pub n_links: usize,
}

impl Lumped {
    /// A rigid body of `m` kg.
    pub fn rigid(m: f64) -> Self {
        let none = Link { i: 0, j: None, k_n_per_m: 0.0, c_n_s_per_m: 0.0 };
        Lumped { rigid_kg: m, masses_kg: [0.0; MAX_MASSES], n: 0, links: [none; MAX_LINKS], n_links: 0 }
    }

    /// Giacomin's one-mass body for a body mass of `m` kg.
    pub fn giacomin(m: f64) -> Self {
        let m1 = 0.6949 * m.powf(1.0485);
        let mut l = Lumped::rigid((m - m1).max(0.0));
        l.masses_kg[0] = m1;
        l.n = 1;
        l.links[0] = Link { i: 0, j: None, k_n_per_m: 6701.58 * m.powf(0.47), c_n_s_per_m: 63.45 * m.powf(0.74) };
        l.n_links = 1;
        l
    }

    /// The whole occupant's mass, kg.
    pub fn total_kg(&self) -> f64 {
        self.rigid_kg + self.masses_kg[..self.n].iter().sum::<f64>()
    }

    /// The moving masses.
    pub fn masses(&self) -> &[f64] {
        &self.masses_kg[..self.n]
    }

    /// The links.
    pub fn links(&self) -> &[Link] {
        &self.links[..self.n_links]
    }

    /// Reads a table: `{"masses_kg": [...], "links": [[i, j, k, c], ...]}` (j = −1: the seat;
    /// `"rigid_kg"` optional). A bad entry is named with its range.
    pub fn from_json(text: &str) -> Result<Lumped, String> {
        #[derive(Deserialize)]
        #[serde(deny_unknown_fields)]
        struct File {
            masses_kg: Vec<f64>,
            links: Vec<[f64; 4]>,
            #[serde(default)]
            rigid_kg: f64,
        }
        let f: File = serde_json::from_str(text).map_err(|e| format!("occupant file: {e}"))?;
        if f.masses_kg.is_empty() || f.masses_kg.len() > MAX_MASSES {
            return Err(format!("occupant file: masses_kg: 1 to {MAX_MASSES} masses (got {})", f.masses_kg.len()));
        }
        if f.links.is_empty() || f.links.len() > MAX_LINKS {
            return Err(format!("occupant file: links: 1 to {MAX_LINKS} links (got {})", f.links.len()));
        }
        let mut l = Lumped::rigid(0.0);
        if !(0.0..=200.0).contains(&f.rigid_kg) {
            return Err(format!("occupant file: rigid_kg {}: allowed 0 to 200 kg", f.rigid_kg));
        }
        l.rigid_kg = f.rigid_kg;
        for (i, m) in f.masses_kg.iter().enumerate() {
            if !(m.is_finite() && (0.1..=200.0).contains(m)) {
                return Err(format!("occupant file: masses_kg[{i}] = {m}: allowed 0.1 to 200 kg"));
            }
            l.masses_kg[i] = *m;
        }
        l.n = f.masses_kg.len();
        for (n, [i, j, k, c]) in f.links.iter().enumerate() {
            let index = |x: f64, what: &str, seat: bool| -> Result<Option<usize>, String> {
                let lo = if seat { -1.0 } else { 0.0 };
                if x.fract() != 0.0 || x < lo || x >= l.n as f64 {
                    let allowed =
                        if seat { format!("-1 (the seat) to {}", l.n - 1) } else { format!("0 to {}", l.n - 1) };
                    return Err(format!("occupant file: links[{n}] {what} = {x}: allowed {allowed}"));
                }
                Ok(if x < 0.0 { None } else { Some(x as usize) })
            };
            let i = index(*i, "i", false)?.unwrap_or(0);
            let j = index(*j, "j", true)?;
            if j == Some(i) {
                return Err(format!("occupant file: links[{n}] joins mass {i} to itself"));
            }
            if !(k.is_finite() && (1.0..=1e9).contains(k)) {
                return Err(format!("occupant file: links[{n}] k = {k}: allowed 1 to 1e9 N/m"));
            }
            if !(c.is_finite() && (0.0..=1e6).contains(c)) {
                return Err(format!("occupant file: links[{n}] c = {c}: allowed 0 to 1e6 N·s/m"));
            }
            l.links[n] = Link { i, j, k_n_per_m: *k, c_n_s_per_m: *c };
        }
        l.n_links = f.links.len();
        // Every mass must hang, through links, on the seat.
        let mut held = [false; MAX_MASSES];
        for _ in 0..MAX_MASSES {
            for link in l.links() {
                let j_held = link.j.is_none_or(|j| held[j]);
                if j_held {
                    held[link.i] = true;
                }
                if held[link.i]
                    && let Some(j) = link.j
                {
                    held[j] = true;
                }
            }
        }
        if let Some(free) = (0..l.n).find(|i| !held[*i]) {
            return Err(format!("occupant file: masses_kg[{free}] is linked to nothing that reaches the seat"));
        }
        Ok(l)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn giacomins_body_is_its_fit_and_keeps_the_whole_mass() {
        let b = Lumped::giacomin(75.0);
        // GRAVI-SH's table at 75 kg: m1 64.26 kg, k1 50 987 N/m, c1 1 549 N·s/m (fn 4.48 Hz).
        assert!((b.masses_kg[0] - 64.26).abs() < 0.01 && (b.links[0].k_n_per_m - 50_987.0).abs() < 1.0);
        assert!((b.links[0].c_n_s_per_m - 1549.0).abs() < 1.0);
        assert!((b.total_kg() - 75.0).abs() < 1e-12);
        let fn_hz = (b.links[0].k_n_per_m / b.masses_kg[0]).sqrt() / std::f64::consts::TAU;
        assert!((fn_hz - 4.48).abs() < 0.01, "{fn_hz}");
    }

    #[test]
    fn a_table_is_read_and_a_bad_entry_named_with_its_range() {
        let ok = Lumped::from_json(r#"{"masses_kg": [30, 5], "links": [[0, -1, 40000, 900], [1, 0, 100000, 500]]}"#)
            .expect("reads");
        assert_eq!((ok.n, ok.n_links, ok.masses()), (2, 2, &[30.0, 5.0][..]));
        assert_eq!(ok.links()[0].j, None);
        for (text, says) in [
            (r#"{"masses_kg": [], "links": [[0, -1, 1, 1]]}"#, "masses_kg: 1 to 4 masses"),
            (r#"{"masses_kg": [30], "links": [[0, -2, 1, 1]]}"#, "links[0] j = -2: allowed -1 (the seat) to 0"),
            (r#"{"masses_kg": [30], "links": [[0, -1, 0, 1]]}"#, "links[0] k = 0: allowed 1 to 1e9 N/m"),
            (r#"{"masses_kg": [30, -1], "links": [[0, -1, 1, 1]]}"#, "masses_kg[1] = -1: allowed 0.1 to 200 kg"),
            (r#"{"masses_kg": [30, 5], "links": [[0, -1, 1, 1]]}"#, "masses_kg[1] is linked to nothing"),
            (r#"{"masses_kg": [30], "links": [[0, -1, 1, 1]], "head": 1}"#, "unknown field"),
            ("not json", "occupant file:"),
        ] {
            let e = Lumped::from_json(text).expect_err(text);
            assert!(e.contains(says), "{text}: {e}");
        }
    }
}
