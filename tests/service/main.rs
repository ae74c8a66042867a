//! The HTTP service's tests, in one crate: the real server on loopback, driven as its users
//! drive it, with bodies validated against `openapi.yaml`.

mod api;
mod batch;
mod blade;
mod connections;
mod contract;
mod figures;
mod hostile;
mod overload;
mod server;
mod shutdown;
mod tracking;
mod views;
mod work;
