//! Ride comfort by ISO 2631-1: the frequency weighting Wk (analog, and as a digital filter for
//! time histories), the methods for shocks (crest factor, running RMS and MTVV, VDV) and the
//! standard's comfort wording; ISO 2631-5's spinal response and dose (`spine`); ISO 5982's seated
//! body's seat-to-head transmissibility (`iso5982`).

pub mod bands;
pub mod iso5982;
pub mod shocks;
pub mod spine;
pub mod weighting;
