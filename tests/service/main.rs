//! The HTTP service's tests, in one crate: the real server on loopback, driven as its users
//! drive it, with bodies validated against `openapi.yaml`.

mod batch;
mod blade;
mod cache;
mod connections;
mod contract;
mod errors;
mod figures;
mod frequencies;
mod hostile;
mod mode_shapes;
mod overload;
mod pinned;
mod server;
mod shutdown;
mod thick;
mod torsion;
mod towers;
mod tracking;
mod transient;
mod twisted;
mod views;
mod work;
