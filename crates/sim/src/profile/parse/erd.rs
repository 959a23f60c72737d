//! The ERD reader (UMTRI's text format, described in [`super`]): the header's counts and
//! interval, the keyword lines up to `END`, then the values.

use std::io::BufRead;

use super::{Lines, number, truncate};
use crate::profile::{Channel, LengthUnit, Profile, ProfileError};

/// Reads an ERD profile.
pub fn read_erd(reader: impl BufRead) -> Result<Profile, ProfileError> {
    let mut lines = Lines::new(reader);
    match lines.next_line()? {
        Some((_, l)) if l.trim_start().to_ascii_uppercase().starts_with("ERDFILEV") => read_erd_body(&mut lines),
        _ => Err(ProfileError::line(1, "an ERD file starts with ERDFILEV2.00")),
    }
}

/// The per-channel fields of an ERD keyword line: whitespace-separated when that gives one per
/// channel, else the format's fixed 8-character columns.
fn erd_fields(rest: &str, n_chan: usize) -> Vec<String> {
    let words: Vec<String> = rest.split_whitespace().map(str::to_owned).collect();
    if words.len() == n_chan {
        return words;
    }
    let chars: Vec<char> = rest.chars().collect();
    chars.chunks(8).map(|c| c.iter().collect::<String>().trim().to_owned()).filter(|s| !s.is_empty()).collect()
}

pub(super) fn read_erd_body<R: BufRead>(lines: &mut Lines<R>) -> Result<Profile, ProfileError> {
    let Some((line2, sizes)) = lines.next_line()? else {
        return Err(ProfileError::line(
            2,
            "missing: the ERD second line holds the channel count, sample count and interval",
        ));
    };
    let fields: Vec<&str> = sizes.split(',').map(str::trim).filter(|s| !s.is_empty()).collect();
    if fields.len() < 6 {
        return Err(ProfileError::line(
            line2,
            format!(
                "has {} comma-separated numbers; an ERD second line has at least 6 (channels, samples, …, interval)",
                fields.len()
            ),
        ));
    }
    let int = |k: usize, what: &str| -> Result<i64, ProfileError> {
        fields[k].parse::<i64>().map_err(|_| {
            ProfileError::line(
                line2,
                format!("{what} (number {}) '{}' is not a whole number", k + 1, truncate(fields[k])),
            )
        })
    };
    let n_chan = int(0, "the channel count")?;
    if !(1..=64).contains(&n_chan) {
        return Err(ProfileError::line(line2, format!("channel count {n_chan}: allowed 1 to 64")));
    }
    let n_chan = n_chan as usize;
    let n_pts = int(1, "the sample count")?;
    let dx_raw = number(fields[5], line2, "sample interval (6th number)")?;

    let mut names: Vec<String> = (1..=n_chan).map(|k| format!("channel {k}")).collect();
    let mut units = vec![LengthUnit::M; n_chan];
    let mut x_unit = LengthUnit::M;
    loop {
        let Some((n, l)) = lines.next_line()? else {
            return Err(ProfileError::line(lines.number, "the header has no END line"));
        };
        if l.trim().eq_ignore_ascii_case("END") {
            break;
        }
        let key: String = l.chars().take(8).collect::<String>().trim().to_ascii_uppercase();
        let rest: String = l.chars().skip(8).collect();
        match key.as_str() {
            "SHORTNAM" => {
                for (k, f) in erd_fields(&rest, n_chan).into_iter().take(n_chan).enumerate() {
                    names[k] = f;
                }
            }
            "UNITSNAM" => {
                for (k, f) in erd_fields(&rest, n_chan).into_iter().take(n_chan).enumerate() {
                    units[k] = LengthUnit::from_key(&f).ok_or_else(|| {
                        ProfileError::line(
                            n,
                            format!(
                                "channel {}: unknown unit '{}': allowed {}",
                                k + 1,
                                truncate(&f),
                                LengthUnit::allowed()
                            ),
                        )
                    })?;
                }
            }
            "XUNITS" => {
                let u = rest.trim();
                x_unit = LengthUnit::from_key(u).ok_or_else(|| {
                    ProfileError::line(
                        n,
                        format!("XUNITS: unknown unit '{}': allowed {}", truncate(u), LengthUnit::allowed()),
                    )
                })?;
            }
            _ => {}
        }
    }
    let dx = dx_raw.abs() * x_unit.metres();
    let mut values: Vec<Vec<f64>> = vec![Vec::new(); n_chan];
    let mut k = 0usize;
    while let Some((n, l)) = lines.next_line()? {
        for tok in l.split(|c: char| c.is_whitespace() || c == ',').filter(|t| !t.is_empty()) {
            let ch = k % n_chan;
            let v = number(tok, n, &names[ch])?;
            values[ch].push(v * units[ch].metres());
            k += 1;
        }
    }
    if k % n_chan != 0 {
        return Err(ProfileError::line(
            lines.number.saturating_sub(1),
            format!("the data end part-way through a sample: {k} values for {n_chan} channels"),
        ));
    }
    let found = k / n_chan;
    if n_pts > 0 && found as i64 != n_pts {
        return Err(ProfileError::line(
            line2,
            format!("announces {n_pts} samples per channel, the file holds {found}"),
        ));
    }
    let channels = names.into_iter().zip(values).map(|(name, elevation_m)| Channel { name, elevation_m }).collect();
    Profile::new(0.0, dx, channels)
}
