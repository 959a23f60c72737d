//! A SCORM 1.2 package's manifest (`imsmanifest.xml`, schema version 1.2): one organisation,
//! one item whose one SCO is the site's page opened on the exercise (`index.html` with the
//! exercise's query as the item's `parameters`, appended by the LMS to the launch address), the
//! site's files listed as the SCO's. The page itself finds the LMS's API and reports the score
//! (`crates/web/src/exercise/scorm.rs`).

use super::xml::escape;

/// The page the SCO launches.
pub const LAUNCH: &str = "index.html";

/// The manifest of a package with `files` (paths in the zip, `/`-separated; the launch page
/// among them), titled `title`, the SCO opened with `query` (with its `?`).
pub fn scorm_manifest(title: &str, query: &str, files: &[String]) -> String {
    let listed: String = files.iter().map(|f| format!("      <file href=\"{}\"/>\n", escape(f))).collect();
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<manifest identifier="qcar_exercise" version="1.0"
    xmlns="http://www.imsproject.org/xsd/imscp_rootv1p1p2"
    xmlns:adlcp="http://www.adlnet.org/xsd/adlcp_rootv1p2"
    xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
    xsi:schemaLocation="http://www.imsproject.org/xsd/imscp_rootv1p1p2 imscp_rootv1p1p2.xsd http://www.imsglobal.org/xsd/imsmd_rootv1p2p1 imsmd_rootv1p2p1.xsd http://www.adlnet.org/xsd/adlcp_rootv1p2 adlcp_rootv1p2.xsd">
  <metadata>
    <schema>ADL SCORM</schema>
    <schemaversion>1.2</schemaversion>
  </metadata>
  <organizations default="qcar_org">
    <organization identifier="qcar_org">
      <title>{t}</title>
      <item identifier="qcar_item" identifierref="qcar_sco" isvisible="true" parameters="{q}">
        <title>{t}</title>
      </item>
    </organization>
  </organizations>
  <resources>
    <resource identifier="qcar_sco" type="webcontent" adlcp:scormtype="sco" href="{LAUNCH}">
{listed}    </resource>
  </resources>
</manifest>
"#,
        t = escape(title),
        q = escape(query),
    )
}

/// Where a question stands, for the score the page reports.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    /// Not yet right, its answer not shown.
    Open,
    /// Checked right before its answer was shown.
    Right,
    /// Its answer was shown (revealed, or the tries used up) before it was right.
    Failed,
}

impl Outcome {
    /// The outcome after `next`: right or failed, it stays.
    pub fn then(self, next: Outcome) -> Outcome {
        match self {
            Outcome::Open => next,
            settled => settled,
        }
    }
}

/// The score (0–100: the share of questions right) and SCORM 1.2's `cmi.core.lesson_status`:
/// `passed` when every question is right, `failed` when every one is settled and one is not
/// right, `incomplete` before.
pub fn score(outcomes: &[Outcome]) -> (f64, &'static str) {
    if outcomes.is_empty() {
        return (0.0, "incomplete");
    }
    let right = outcomes.iter().filter(|o| **o == Outcome::Right).count();
    let raw = (100.0 * right as f64 / outcomes.len() as f64 * 100.0).round() / 100.0;
    let status = if right == outcomes.len() {
        "passed"
    } else if outcomes.iter().all(|o| *o != Outcome::Open) {
        "failed"
    } else {
        "incomplete"
    };
    (raw, status)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_score_is_the_share_right_and_the_status_follows() {
        use Outcome::*;
        assert_eq!(score(&[Open, Open]), (0.0, "incomplete"));
        assert_eq!(score(&[Right, Open]), (50.0, "incomplete"));
        assert_eq!(score(&[Right, Failed, Right]), (66.67, "failed"));
        assert_eq!(score(&[Right, Right]), (100.0, "passed"));
        assert_eq!(Right.then(Failed), Right, "right stays right");
        assert_eq!(Failed.then(Right), Failed, "an answer seen stays seen");
        assert_eq!(Open.then(Right), Right);
    }

    #[test]
    fn the_manifest_is_scorm_12_with_one_sco() {
        let m = scorm_manifest("Bounce & pitch", "?model=seat&q1=seat-hz", &["index.html".into(), "a.wasm".into()]);
        assert!(m.contains("<schemaversion>1.2</schemaversion>"));
        assert!(m.contains(r#"adlcp:scormtype="sco" href="index.html""#));
        assert!(m.contains(r#"parameters="?model=seat&amp;q1=seat-hz""#));
        assert!(m.contains("<title>Bounce &amp; pitch</title>"));
        assert!(m.contains(r#"<file href="a.wasm"/>"#));
    }
}
