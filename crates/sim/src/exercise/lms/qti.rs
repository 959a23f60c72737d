//! A QTI 1.2 package that Canvas imports as question banks ("Import Course Content" → "QTI .zip
//! file"), laid out as Canvas's own QTI export: `imsmanifest.xml` listing one resource of type
//! `imsqti_xmlv1p2` per bank, each bank an `<objectbank>` with its `bank_title`, each question a
//! `numerical_question` whose answer is exact with a margin
//! (`<or><varequal>x</varequal><and><vargte>x − m</vargte><varlte>x + m</varlte></and></or>`,
//! which Canvas reads back as its exact answer and margin).
//!
//! Classic Quizzes have no numerical question of several parts, so each asked quantity is its
//! own bank (one question per variant): a quiz takes one question from each bank's group. Each
//! question carries its own variant's link, so it stands on its own.

use super::xml::{escape, html_text};
use super::{Asked, Bank, Variant, ask_text, number};

/// The files of the package: (path in the zip, text).
pub fn qti_files(bank: &Bank) -> Vec<(String, String)> {
    let asked = bank.variants.first().map_or(0, |v| v.questions.len());
    let banks: Vec<(String, String)> = (0..asked)
        .map(|q| {
            let first = &bank.variants[0].questions[q];
            let title = if asked == 1 {
                bank.title.clone()
            } else {
                format!("{}: question {} ({})", bank.title, q + 1, first.key)
            };
            (format!("qcar_bank_{}", q + 1), title)
        })
        .collect();
    let mut files = vec![("imsmanifest.xml".to_string(), manifest(&banks))];
    for (q, (ident, title)) in banks.iter().enumerate() {
        files.push((format!("{ident}/{ident}.xml"), objectbank(ident, title, bank, q)));
    }
    files
}

fn manifest(banks: &[(String, String)]) -> String {
    let resources: String = banks
        .iter()
        .map(|(ident, _)| {
            format!(
                "    <resource identifier=\"{ident}\" type=\"imsqti_xmlv1p2\">\n      <file href=\"{ident}/{ident}.xml\"/>\n    </resource>\n"
            )
        })
        .collect();
    format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<manifest identifier=\"qcar_export\" xmlns=\"http://www.imsglobal.org/xsd/imsccv1p1/imscp_v1p1\" xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" xsi:schemaLocation=\"http://www.imsglobal.org/xsd/imsccv1p1/imscp_v1p1 http://www.imsglobal.org/xsd/imscp_v1p1.xsd\">\n  <metadata>\n    <schema>IMS Content</schema>\n    <schemaversion>1.1.3</schemaversion>\n  </metadata>\n  <organizations/>\n  <resources>\n{resources}  </resources>\n</manifest>\n"
    )
}

fn field(label: &str, entry: &str) -> String {
    format!(
        "<qtimetadatafield><fieldlabel>{}</fieldlabel><fieldentry>{}</fieldentry></qtimetadatafield>",
        escape(label),
        escape(entry)
    )
}

/// HTML as `mattext` carries it: escaped once more.
fn mattext(html: &str) -> String {
    format!("<mattext texttype=\"text/html\">{}</mattext>", escape(html))
}

fn feedback(ident: &str, html: &str) -> String {
    format!(
        "      <itemfeedback ident=\"{ident}\"><flow_mat><material>{}</material></flow_mat></itemfeedback>\n",
        mattext(html)
    )
}

fn objectbank(ident: &str, title: &str, bank: &Bank, q: usize) -> String {
    let items: String = bank.variants.iter().filter_map(|v| v.questions.get(q).map(|a| item(title, v, q, a))).collect();
    format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<questestinterop xmlns=\"http://www.imsglobal.org/xsd/ims_qtiasiv1p2\" xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" xsi:schemaLocation=\"http://www.imsglobal.org/xsd/ims_qtiasiv1p2 http://www.imsglobal.org/xsd/ims_qtiasiv1p2p1.xsd\">\n  <objectbank ident=\"{ident}\">\n    <qtimetadata>{}</qtimetadata>\n{items}  </objectbank>\n</questestinterop>\n",
        field("bank_title", title)
    )
}

fn item(title: &str, v: &Variant, q: usize, a: &Asked) -> String {
    let ident = format!("qcar_q{}_v{}", q + 1, v.number);
    let text = format!(
        "<p>Open <a href=\"{}\" target=\"_blank\">your car in Quarter-Car Lab</a> (variant {}).</p><p>{}</p>",
        html_text(&v.link).replace('"', "&quot;"),
        v.number,
        html_text(&ask_text(a))
    );
    let hint = a
        .hint
        .clone()
        .unwrap_or_else(|| "Not within the tolerance: check your working against the page's panels.".into());
    let (x, m) = (a.answer, a.tolerance);
    let mut s =
        format!("    <item ident=\"{ident}\" title=\"{}\">\n", escape(&format!("{title}, variant {}", v.number)));
    s += &format!(
        "      <itemmetadata><qtimetadata>{}{}</qtimetadata></itemmetadata>\n",
        field("question_type", "numerical_question"),
        field("points_possible", "1.0")
    );
    s += &format!(
        "      <presentation>\n        <material>{}</material>\n        <response_str ident=\"response1\" rcardinality=\"Single\">\n          <render_fib fibtype=\"Decimal\"><response_label ident=\"answer1\"/></render_fib>\n        </response_str>\n      </presentation>\n",
        mattext(&text)
    );
    s += &format!(
        "      <resprocessing>\n        <outcomes><decvar maxvalue=\"100\" minvalue=\"0\" varname=\"SCORE\" vartype=\"Decimal\"/></outcomes>\n        <respcondition continue=\"No\">\n          <conditionvar>\n            <or>\n              <varequal respident=\"response1\">{}</varequal>\n              <and>\n                <vargte respident=\"response1\">{}</vargte>\n                <varlte respident=\"response1\">{}</varlte>\n              </and>\n            </or>\n          </conditionvar>\n          <setvar action=\"Set\" varname=\"SCORE\">100</setvar>\n          <displayfeedback feedbacktype=\"Response\" linkrefid=\"correct_fb\"/>\n        </respcondition>\n        <respcondition continue=\"Yes\">\n          <conditionvar><other/></conditionvar>\n          <displayfeedback feedbacktype=\"Response\" linkrefid=\"general_incorrect_fb\"/>\n        </respcondition>\n      </resprocessing>\n",
        number(x),
        number(x - m),
        number(x + m)
    );
    s += &feedback("general_fb", &format!("<p>{}</p>", html_text(a.working)));
    s += &feedback("correct_fb", "<p>Right.</p>");
    s += &feedback("general_incorrect_fb", &format!("<p>{}</p>", html_text(&hint)));
    s += "    </item>\n";
    s
}
