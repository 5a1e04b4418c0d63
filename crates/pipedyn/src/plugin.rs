//! Everything a plugin crate needs, in one import: `use pipedyn::plugin::*;`.
