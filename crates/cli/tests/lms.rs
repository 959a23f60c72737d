//! `qcar exercise … --moodle-xml | --qti | --scorm`: the files an LMS imports, read back as the
//! LMS would (the elements and attributes Moodle's `qformat_xml` reads, the QTI 1.2 Canvas
//! converts, SCORM 1.2's manifest), every variant's answer and tolerance those of `qcar exercise
//! --variants --json`, and bad input named (exit 2; an unwritable file exit 1).

mod common;

use std::io::Read;
use std::path::{Path, PathBuf};

use common::{json, qcar};

const URL: &str = "https://example.org/qcar/";

fn temp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("qcar-lms-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temp folder");
    dir
}

fn children<'a>(n: roxmltree::Node<'a, 'a>, tag: &str) -> Vec<roxmltree::Node<'a, 'a>> {
    n.children().filter(|c| c.has_tag_name(tag)).collect()
}

fn child<'a>(n: roxmltree::Node<'a, 'a>, tag: &str) -> roxmltree::Node<'a, 'a> {
    children(n, tag).into_iter().next().unwrap_or_else(|| panic!("<{tag}> in <{}>", n.tag_name().name()))
}

/// The text of `<tag><text>…</text></tag>` (CDATA read as text).
fn text_of(n: roxmltree::Node, tag: &str) -> String {
    child(child(n, tag), "text").text().unwrap_or("").to_string()
}

/// Equal to the last bit or one: serde_json's default float parser (without its
/// `float_roundtrip` feature) may land one unit in the last place off the printed number.
fn same(a: f64, b: f64) -> bool {
    (a - b).abs() <= 2.0 * f64::EPSILON * a.abs().max(b.abs())
}

fn number(s: &str) -> f64 {
    // Moodle's and Canvas's readers: a dot, no thousands separator.
    assert!(!s.contains(',') && !s.contains('e'), "{s}");
    s.trim().parse().unwrap_or_else(|_| panic!("a number: {s}"))
}

fn unzip(path: &Path) -> Vec<(String, String)> {
    let mut z = zip::ZipArchive::new(std::fs::File::open(path).expect("the zip")).expect("a zip");
    (0..z.len())
        .map(|i| {
            let mut f = z.by_index(i).expect("an entry");
            let mut bytes = Vec::new();
            f.read_to_end(&mut bytes).expect("reads");
            (f.name().to_string(), String::from_utf8_lossy(&bytes).into_owned())
        })
        .collect()
}

#[test]
fn a_moodle_bank_has_one_numerical_question_per_variant_with_the_clis_answers() {
    let dir = temp("moodle");
    let file = dir.join("bank.xml");
    let common = [
        "exercise",
        "--ask",
        "body-bounce-hz",
        "--hint",
        "√(k/m) & more",
        "--variants",
        "6",
        "--vary",
        "ms=200..320",
        "--url",
        URL,
        "--title",
        "Bounce",
    ];
    let list = json(&[&common[..], &["--json"]].concat());
    let (code, out, err) = qcar(&[&common[..], &["--moodle-xml", file.to_str().expect("utf-8")]].concat());
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("wrote") && out.contains("Moodle XML"), "{out}");
    let xml = std::fs::read_to_string(&file).expect("written");
    let doc = roxmltree::Document::parse(&xml).expect("well-formed XML");
    let quiz = doc.root_element();
    assert_eq!(quiz.tag_name().name(), "quiz");
    let qs = children(quiz, "question");
    assert_eq!(qs[0].attribute("type"), Some("category"));
    assert_eq!(text_of(qs[0], "category"), "$course$/top/Quarter-Car Lab/Bounce");
    assert!(child(qs[0], "info").attribute("format").is_some(), "Moodle indexes info's format");
    let variants = list.as_array().expect("variants");
    assert_eq!(qs.len(), 1 + variants.len());
    for (q, v) in qs[1..].iter().zip(variants) {
        assert_eq!(q.attribute("type"), Some("numerical"));
        assert!(!text_of(*q, "name").is_empty(), "a name (Moodle requires it)");
        assert_eq!(child(*q, "questiontext").attribute("format"), Some("html"));
        let text = text_of(*q, "questiontext");
        let link = v["query"].as_str().expect("a link");
        assert!(link.starts_with(URL), "{link}");
        assert!(text.contains(&link.replace('&', "&amp;")), "the variant's own link in {text}");
        let answers = children(*q, "answer");
        let right = answers[0];
        assert_eq!(right.attribute("fraction"), Some("100"));
        let want = v["answers"]["body-bounce-hz"].as_f64().expect("an answer");
        let got = number(child(right, "text").text().expect("text"));
        assert!(same(got, want), "the CLI's answer to every digit: {got} vs {want}");
        let tol = number(child(right, "tolerance").text().expect("tolerance"));
        assert!((tol - 0.02 * want).abs() <= 1e-12 * want, "2 % as Moodle's absolute tolerance: {tol}");
        // The catch-all answer carries the hint as feedback; the unit is stated.
        assert_eq!(child(answers[1], "text").text(), Some("*"));
        assert!(text_of(answers[1], "feedback").contains("√(k/m) &amp; more"));
        let unit = child(child(child(*q, "units"), "unit"), "unit_name").text();
        assert_eq!(unit, Some("Hz"));
        assert!(xml.contains("<![CDATA[<p>Open <a href="), "HTML in CDATA");
    }
}

#[test]
fn several_questions_make_one_cloze_question_per_variant() {
    let dir = temp("cloze");
    let file = dir.join("bank.xml");
    let common = [
        "exercise",
        "--ask",
        "body-bounce-hz,wheel-hop-hz",
        "--tolerance",
        "0.05",
        "--variants",
        "3",
        "--vary",
        "ks=15000..25000",
        "--url",
        URL,
    ];
    let list = json(&[&common[..], &["--json"]].concat());
    let (code, _, err) = qcar(&[&common[..], &["--moodle-xml", file.to_str().expect("utf-8")]].concat());
    assert_eq!(code, 0, "{err}");
    let xml = std::fs::read_to_string(&file).expect("written");
    let doc = roxmltree::Document::parse(&xml).expect("well-formed XML");
    let qs = children(doc.root_element(), "question");
    for (q, v) in qs[1..].iter().zip(list.as_array().expect("variants")) {
        assert_eq!(q.attribute("type"), Some("cloze"));
        let text = text_of(*q, "questiontext");
        let gaps: Vec<(f64, f64)> = text
            .split("{1:NUMERICAL:=")
            .skip(1)
            .map(|g| {
                let (x, rest) = g.split_once(':').expect("answer:tolerance");
                (number(x), number(rest.split_once('#').expect("feedback").0))
            })
            .collect();
        assert_eq!(gaps.len(), 2, "{text}");
        for ((x, tol), key) in gaps.into_iter().zip(["body-bounce-hz", "wheel-hop-hz"]) {
            let want = v["answers"][key].as_f64().expect("an answer");
            assert!(same(x, want) && tol == 0.05, "{key}: {x} ± {tol} vs {want}");
        }
    }
}

#[test]
fn a_qti_package_is_canvass_question_bank_with_exact_answers_and_margins() {
    let dir = temp("qti");
    let file = dir.join("bank.zip");
    let common = [
        "exercise",
        "--model",
        "seat",
        "--ask",
        "seat-value",
        "--variants",
        "4",
        "--vary",
        "seat-cs=300..1200",
        "--url",
        URL,
    ];
    let list = json(&[&common[..], &["--json"]].concat());
    let (code, out, err) = qcar(&[&common[..], &["--qti", file.to_str().expect("utf-8")]].concat());
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("QTI"), "{out}");
    let files = unzip(&file);
    let names: Vec<&str> = files.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(names, ["imsmanifest.xml", "qcar_bank_1/qcar_bank_1.xml"]);
    let manifest = roxmltree::Document::parse(&files[0].1).expect("XML");
    let res = manifest.descendants().find(|n| n.has_tag_name("resource")).expect("a resource");
    assert_eq!(res.attribute("type"), Some("imsqti_xmlv1p2"));
    let bank = roxmltree::Document::parse(&files[1].1).expect("XML");
    let ob = child(bank.root_element(), "objectbank");
    assert!(files[1].1.contains("<fieldlabel>bank_title</fieldlabel>"));
    let items = children(ob, "item");
    for (item, v) in items.iter().zip(list.as_array().expect("variants")) {
        assert!(files[1].1.contains("numerical_question"));
        let want = v["answers"]["seat-value"].as_f64().expect("an answer");
        let get =
            |tag: &str| number(item.descendants().find(|n| n.has_tag_name(tag)).and_then(|n| n.text()).expect(tag));
        assert!(same(get("varequal"), want), "{} vs {want}", get("varequal"));
        let margin = get("varlte") - want;
        assert!((margin - 0.02 * want).abs() < 1e-9 * want, "{margin}");
        assert!((want - get("vargte") - margin).abs() < 1e-9 * want);
        let text = item.descendants().find(|n| n.has_tag_name("mattext")).and_then(|n| n.text()).expect("text");
        assert!(text.contains(&v["query"].as_str().expect("link").replace('&', "&amp;")), "{text}");
    }
}

#[test]
fn a_scorm_package_holds_the_manifest_and_the_site() {
    let dir = temp("scorm");
    let site = dir.join("dist");
    std::fs::create_dir_all(site.join("assets")).expect("a site");
    std::fs::write(site.join("index.html"), "<!doctype html>").expect("a page");
    std::fs::write(site.join("assets/app.wasm"), [0u8, 97, 115, 109]).expect("a file");
    let file = dir.join("exercise.zip");
    let ex = json(&["exercise", "--model", "half-car", "--ask", "pitch-hz", "--title", "Pitch", "--json"]);
    let (code, out, err) = qcar(&[
        "exercise",
        "--model",
        "half-car",
        "--ask",
        "pitch-hz",
        "--title",
        "Pitch",
        "--scorm",
        file.to_str().expect("utf-8"),
        "--site",
        site.to_str().expect("utf-8"),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("SCORM 1.2"), "{out}");
    let files = unzip(&file);
    let names: Vec<&str> = files.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(names, ["imsmanifest.xml", "assets/app.wasm", "index.html"], "the manifest at the root");
    let doc = roxmltree::Document::parse(&files[0].1).expect("XML");
    let version = doc.descendants().find(|n| n.has_tag_name("schemaversion")).and_then(|n| n.text());
    assert_eq!(version, Some("1.2"));
    let item = doc.descendants().find(|n| n.has_tag_name("item")).expect("an item");
    assert_eq!(item.attribute("parameters"), ex["query"].as_str(), "the exercise's query");
    let res = doc.descendants().find(|n| n.has_tag_name("resource")).expect("a resource");
    assert_eq!(res.attribute(("http://www.adlnet.org/xsd/adlcp_rootv1p2", "scormtype")), Some("sco"));
    assert_eq!(res.attribute("href"), Some("index.html"));
    assert!(files[0].1.contains("xmlns:adlcp="), "Moodle's parser reads the adlcp prefix literally");
}

#[test]
fn bad_lms_input_is_named() {
    let dir = temp("bad");
    let xml = dir.join("b.xml");
    let xml = xml.to_str().expect("utf-8");
    let (code, _, err) = qcar(&["exercise", "--ask", "ms", "--moodle-xml", xml]);
    assert_eq!(code, 2);
    assert!(err.contains("--moodle-xml: needs --url"), "{err}");
    let (code, _, err) = qcar(&["exercise", "--ask", "ms", "--moodle-xml", xml, "--url", "example.org/qcar"]);
    assert_eq!(code, 2);
    assert!(err.contains("--url \"example.org/qcar\": not http(s)"), "{err}");
    let (code, _, err) = qcar(&["exercise", "--ask", "ms", "--qti", "/no/such/folder/b.zip", "--url", URL]);
    assert_eq!(code, 1);
    assert!(err.contains("cannot write /no/such/folder/b.zip"), "{err}");
    let (code, _, err) =
        qcar(&["exercise", "--ask", "ms", "--scorm", xml, "--site", dir.join("nothing").to_str().expect("utf-8")]);
    assert_eq!(code, 2);
    assert!(err.contains("not a built site"), "{err}");
    let (code, _, err) = qcar(&["exercise", "--ask", "ms", "--scorm", xml]);
    assert_eq!(code, 2, "--scorm needs --site: {err}");
}
