//! What an exercise hides from the bump panel it shares with the quarter car's page: set once
//! by the exercise page before it mounts, read where the panel would print a damper
//! coefficient (the schematic's "Cc = … acts" label). The panel's damper-coefficient and
//! force–velocity charts are left out by the exercise page's style (`.hides-damper`).

use std::cell::Cell;

thread_local! {
    static DAMPER_HIDDEN: Cell<bool> = const { Cell::new(false) };
}

/// The exercise hides Cc or Cr.
pub fn hide_damper() {
    DAMPER_HIDDEN.with(|d| d.set(true));
}

/// Whether the damper's coefficients are hidden.
pub fn damper_hidden() -> bool {
    DAMPER_HIDDEN.with(Cell::get)
}
