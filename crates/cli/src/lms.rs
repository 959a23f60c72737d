//! `qcar exercise … --moodle-xml FILE | --qti FILE.zip | --scorm FILE.zip --site DIST`: an
//! exercise's bank of variants or its SCORM package written to files (the texts are the
//! simulation's, `qcar_sim::exercise::lms`; here only the files and the zips). A file that
//! cannot be written, or a site folder that is not a built site, is named (exit code 1 and 2).

use std::io::Write;
use std::path::{Path, PathBuf};

use qcar_sim::exercise::lms::scorm::{LAUNCH, scorm_manifest};
use qcar_sim::exercise::lms::{Bank, moodle::moodle_xml, qti::qti_files};

use crate::Failure;

/// Where an exercise's LMS files go.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct LmsOutputs {
    /// `--moodle-xml FILE`.
    pub moodle_xml: Option<PathBuf>,
    /// `--qti FILE.zip`.
    pub qti: Option<PathBuf>,
    /// `--scorm FILE.zip` and `--site DIST`.
    pub scorm: Option<(PathBuf, PathBuf)>,
}

impl LmsOutputs {
    /// Whether any is asked.
    pub fn any(&self) -> bool {
        self.moodle_xml.is_some() || self.qti.is_some() || self.scorm.is_some()
    }
}

fn cannot(path: &Path, e: impl std::fmt::Display) -> Failure {
    Failure::Run(format!("cannot write {}: {e}", path.display()))
}

/// Writes `bank` as Moodle XML into `path`; what to print.
pub fn write_moodle(path: &Path, bank: &Bank) -> Result<String, Failure> {
    std::fs::write(path, moodle_xml(bank)).map_err(|e| cannot(path, e))?;
    Ok(format!("wrote {} (Moodle XML: {} questions in one category)\n", path.display(), bank.variants.len()))
}

/// Writes `bank` as a QTI 1.2 zip into `path`; what to print.
pub fn write_qti(path: &Path, bank: &Bank) -> Result<String, Failure> {
    let files = qti_files(bank);
    let banks = files.len() - 1;
    zip(path, files.into_iter().map(|(name, text)| (name, text.into_bytes())))?;
    Ok(format!(
        "wrote {} (QTI 1.2 for Canvas: {banks} question bank(s) of {} questions)\n",
        path.display(),
        bank.variants.len()
    ))
}

/// The built site's files below `site`, as (path in the zip, bytes), sorted; the site must
/// have its page (`index.html`).
fn site_files(site: &Path) -> Result<Vec<(String, Vec<u8>)>, Failure> {
    if !site.join(LAUNCH).is_file() {
        return Err(Failure::Usage(format!(
            "--site {}: not a built site (no {LAUNCH}; build it with `trunk build --release`, then give its dist/ folder)",
            site.display()
        )));
    }
    let mut out = Vec::new();
    let mut stack = vec![site.to_path_buf()];
    while let Some(dir) = stack.pop() {
        let entries =
            std::fs::read_dir(&dir).map_err(|e| Failure::Run(format!("--site: cannot read {}: {e}", dir.display())))?;
        for entry in entries {
            let path = entry.map_err(|e| Failure::Run(format!("--site: {e}")))?.path();
            if path.is_dir() {
                stack.push(path);
            } else {
                let rel = path.strip_prefix(site).unwrap_or(&path);
                let name = rel.components().map(|c| c.as_os_str().to_string_lossy()).collect::<Vec<_>>().join("/");
                if name == "imsmanifest.xml" {
                    continue;
                }
                let bytes = std::fs::read(&path)
                    .map_err(|e| Failure::Run(format!("--site: cannot read {}: {e}", path.display())))?;
                out.push((name, bytes));
            }
        }
    }
    out.sort_by(|a, b| a.0.cmp(&b.0));
    Ok(out)
}

/// Writes the SCORM 1.2 package of the exercise `query` (with its `?`), titled `title`: the
/// manifest and the site in `site`; what to print.
pub fn write_scorm(path: &Path, site: &Path, title: &str, query: &str) -> Result<String, Failure> {
    let files = site_files(site)?;
    let names: Vec<String> = files.iter().map(|(n, _)| n.clone()).collect();
    let manifest = scorm_manifest(title, query, &names);
    let n = files.len();
    zip(path, std::iter::once(("imsmanifest.xml".to_string(), manifest.into_bytes())).chain(files))?;
    Ok(format!("wrote {} (SCORM 1.2: one SCO, the exercise, and the site's {n} files)\n", path.display()))
}

/// A zip of `files` (deflated) at `path`.
fn zip(path: &Path, files: impl Iterator<Item = (String, Vec<u8>)>) -> Result<(), Failure> {
    let file = std::fs::File::create(path).map_err(|e| cannot(path, e))?;
    let mut z = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    for (name, bytes) in files {
        z.start_file(name, options).map_err(|e| cannot(path, e))?;
        z.write_all(&bytes).map_err(|e| cannot(path, e))?;
    }
    z.finish().map_err(|e| cannot(path, e))?;
    Ok(())
}
