//! One module per subcommand; each exposes its clap `Args` and `run`.

pub mod compare_slip;
pub mod convergence;
pub mod critical;
pub mod curve;
pub mod events;
pub mod frequencies;
pub mod map;
pub mod modes;
pub mod plugins;
pub mod reproduce;
pub mod response;
pub mod shapes;
pub mod study;
pub mod sweep;
