//! A panic hook that reports instead of freezing: the message goes to the console and into a
//! banner at the top of the page asking the user to reload.

use std::panic::PanicHookInfo;

fn report(info: &PanicHookInfo<'_>) {
    let msg = format!("Quarter-Car Lab hit an internal error and stopped updating: {info}");
    web_sys::console::error_1(&msg.clone().into());
    let Some(doc) = web_sys::window().and_then(|w| w.document()) else { return };
    let Some(body) = doc.body() else { return };
    let Ok(banner) = doc.create_element("div") else { return };
    banner.set_id("panic-banner");
    banner.set_class_name("panic-banner");
    banner.set_attribute("role", "alert").ok();
    banner.set_text_content(Some(&format!("{msg}. Please reload the page; the link keeps your settings.")));
    body.prepend_with_node_1(&banner).ok();
}

/// Installs the hook (idempotent).
pub fn install() {
    std::panic::set_hook(Box::new(report));
}
