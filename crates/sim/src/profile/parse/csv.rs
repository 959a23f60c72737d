//! The CSV reader (the format is described in [`super`]): header, optional unit row, one
//! distance column and the channels, at a constant interval.

use std::io::BufRead;

use super::{Lines, ReadOptions, is_comment_or_blank, number, truncate};
use crate::profile::{Channel, LengthUnit, Profile, ProfileError};

fn delimiter_of(header: &str) -> char {
    [',', ';', '\t'].into_iter().find(|d| header.contains(*d)).unwrap_or(',')
}

/// A header cell split into its name and the unit it states: `left (mm)`, `x [ft]`,
/// `elevation_mm`. A bracketed unit that is not known is an error; an unknown `_suffix` is
/// part of the name.
fn name_and_unit(cell: &str, line: usize) -> Result<(String, Option<LengthUnit>), ProfileError> {
    let cell = cell.trim().trim_matches('"').trim();
    for (open, close) in [('(', ')'), ('[', ']')] {
        if let (Some(a), true) = (cell.rfind(open), cell.ends_with(close)) {
            let unit = &cell[a + 1..cell.len() - 1];
            let name = cell[..a].trim().to_owned();
            return match LengthUnit::from_key(unit) {
                Some(u) => Ok((name, Some(u))),
                None => Err(ProfileError::line(
                    line,
                    format!("column '{name}': unknown unit '{}': allowed {}", truncate(unit), LengthUnit::allowed()),
                )),
            };
        }
    }
    if let Some(i) = cell.rfind('_')
        && let Some(u) = LengthUnit::from_key(&cell[i + 1..])
        && i > 0
    {
        return Ok((cell[..i].to_owned(), Some(u)));
    }
    Ok((cell.to_owned(), None))
}

const DISTANCE_NAMES: [&str; 6] = ["distance", "x", "station", "chainage", "dist", "position"];

/// Reads a CSV profile.
pub fn read_csv(reader: impl BufRead, options: &ReadOptions) -> Result<Profile, ProfileError> {
    let mut lines = Lines::new(reader);
    let Some((_, first)) = lines.next_line()? else {
        return Err(ProfileError::line(1, "the file is empty: expected a header naming the columns"));
    };
    let first = first.to_owned();
    read_csv_from(&mut lines, first, options)
}

/// Tracks the distance column: constant interval, increasing.
struct Spacing {
    first_m: f64,
    last_m: f64,
    interval_m: Option<f64>,
    count: usize,
}

impl Spacing {
    fn push(&mut self, x_m: f64, line: usize) -> Result<(), ProfileError> {
        if self.count == 0 {
            self.first_m = x_m;
        } else {
            let step = x_m - self.last_m;
            if step <= 0.0 {
                return Err(ProfileError::line(
                    line,
                    format!("distance {x_m} m does not increase (the sample before is at {} m)", self.last_m),
                ));
            }
            match self.interval_m {
                None => self.interval_m = Some(step),
                Some(dx) if step > 1.5 * dx => {
                    return Err(ProfileError::line(
                        line,
                        format!(
                            "gap of {step:.6} m since the sample before ({:.1} sample intervals of {dx} m): \
                             the IRI needs an unbroken profile; split the file at the gap",
                            step / dx
                        ),
                    ));
                }
                Some(dx) if (step - dx).abs() > 0.1 * dx => {
                    return Err(ProfileError::line(
                        line,
                        format!(
                            "uneven spacing: {step:.6} m since the sample before, the file started at {dx} m; \
                             the IRI needs a constant sample interval (within 10 %)"
                        ),
                    ));
                }
                Some(_) => {}
            }
        }
        self.last_m = x_m;
        self.count += 1;
        Ok(())
    }

    fn mean_interval_m(&self) -> Option<f64> {
        (self.count >= 2).then(|| (self.last_m - self.first_m) / (self.count - 1) as f64)
    }
}

pub(super) fn read_csv_from<R: BufRead>(
    lines: &mut Lines<R>,
    first: String,
    options: &ReadOptions,
) -> Result<Profile, ProfileError> {
    // The header: the first line that is not a comment.
    let mut header = first;
    let mut header_line = 1;
    while is_comment_or_blank(&header) {
        match lines.next_line()? {
            Some((n, l)) => (header_line, header) = (n, l.to_owned()),
            None => {
                return Err(ProfileError::line(
                    lines.number,
                    "no header line: expected column names such as distance_m,elevation_mm",
                ));
            }
        }
    }
    let delim = delimiter_of(&header);
    let mut names = Vec::new();
    let mut units = Vec::new();
    for cell in header.split(delim) {
        let (name, unit) = name_and_unit(cell, header_line)?;
        if name.is_empty() {
            return Err(ProfileError::line(header_line, "a column has no name"));
        }
        names.push(name);
        units.push(unit);
    }
    if names.len() < 2 {
        return Err(ProfileError::line(
            header_line,
            format!(
                "found {} column: a profile needs a distance column and at least one elevation column",
                names.len()
            ),
        ));
    }
    if names.iter().all(|n| n.parse::<f64>().is_ok()) {
        return Err(ProfileError::line(
            header_line,
            "starts with numbers: the first line must name the columns (e.g. distance_m,elevation_mm)",
        ));
    }
    let dist_col = names.iter().position(|n| DISTANCE_NAMES.contains(&n.to_ascii_lowercase().as_str())).unwrap_or(0);

    let mut spacing = Spacing { first_m: 0.0, last_m: 0.0, interval_m: None, count: 0 };
    let mut values: Vec<Vec<f64>> = vec![Vec::new(); names.len()];
    let mut scale: Option<Vec<f64>> = None;
    let mut data_seen = false;
    while let Some((n, line)) = lines.next_line()? {
        if is_comment_or_blank(line) {
            continue;
        }
        let cells: Vec<&str> = line.split(delim).collect();
        if cells.len() != names.len() {
            return Err(ProfileError::line(
                n,
                format!("has {} values, the header names {} columns", cells.len(), names.len()),
            ));
        }
        // A unit row: right after the header, every cell a unit (or empty).
        if !data_seen && cells.iter().all(|c| c.trim().is_empty() || c.trim().parse::<f64>().is_err()) {
            for (k, c) in cells.iter().enumerate() {
                let c = c.trim().trim_matches('"').trim_matches(|ch| ch == '(' || ch == ')' || ch == '[' || ch == ']');
                if c.is_empty() {
                    continue;
                }
                let u = LengthUnit::from_key(c).ok_or_else(|| {
                    ProfileError::line(
                        n,
                        format!(
                            "column '{}': unknown unit '{}': allowed {}",
                            names[k],
                            truncate(c),
                            LengthUnit::allowed()
                        ),
                    )
                })?;
                units[k] = Some(u);
            }
            data_seen = true;
            continue;
        }
        data_seen = true;
        let scale = scale.get_or_insert_with(|| {
            (0..names.len())
                .map(|k| {
                    let default = if k == dist_col { options.distance_unit } else { options.elevation_unit };
                    units[k].or(default).unwrap_or(LengthUnit::M).metres()
                })
                .collect()
        });
        for (k, cell) in cells.iter().enumerate() {
            let v = number(cell, n, &names[k])? * scale[k];
            if k == dist_col {
                spacing.push(v, n)?;
            } else {
                values[k].push(v);
            }
        }
    }
    let interval = spacing.mean_interval_m().ok_or_else(|| {
        ProfileError::field("profile length", format!("{} samples: a profile needs at least two", spacing.count))
    })?;
    let channels = names
        .into_iter()
        .zip(values)
        .enumerate()
        .filter(|(k, _)| *k != dist_col)
        .map(|(_, (name, elevation_m))| Channel { name, elevation_m })
        .collect();
    Profile::new(spacing.first_m, interval, channels)
}
