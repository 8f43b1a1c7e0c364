//! Conic problems in standard form.
