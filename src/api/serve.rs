//! The production accept path, shared by the binary and the tests: one acceptor on the calling
//! thread hands each connection (admitted by the [`Registry`]: cap, timeouts) round robin to
//! a worker thread, which runs its own single-threaded runtime and serves the router there, so
//! that a request is read, solved and answered on one thread with no hand-off (heavy requests
//! still go to the blocking pool, bounded by the shared gates of the state). On `shutdown` the
//! listener closes, the workers take no more, and each connection closes when idle or at the
//! end of the grace period.

use std::future::Future;
use std::sync::Arc;
use std::time::Duration;

use crate::api::connections::{Registry, Ticket};
use crate::api::{AppState, app};

/// A connection handed to a worker thread, with its place in the registry.
type Handed = (std::net::TcpStream, Ticket);

/// Serves `state`'s router on `listener` with `threads` worker threads until `shutdown`
/// resolves, then waits for the workers (blocking the calling thread throughout).
pub fn serve_blocking(
    listener: std::net::TcpListener,
    state: AppState,
    threads: usize,
    shutdown: impl Future<Output = ()>,
) -> std::io::Result<()> {
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()?;
    listener.set_nonblocking(true)?;
    let listener = {
        let _entered = runtime.enter();
        tokio::net::TcpListener::from_std(listener)?
    };
    let registry = Registry::new(&state.limits);
    let router = app(state);
    let (stop, stopped) = tokio::sync::watch::channel(false);
    let mut queues = Vec::with_capacity(threads.max(1));
    let mut handles = Vec::with_capacity(threads.max(1));
    for i in 0..threads.max(1) {
        let (queue, connections) = tokio::sync::mpsc::unbounded_channel();
        let (registry, router, stopped) = (registry.clone(), router.clone(), stopped.clone());
        handles.push(
            std::thread::Builder::new()
                .name(format!("spinmodes-worker-{i}"))
                .spawn(move || serve_connections(connections, registry, router, stopped))?,
        );
        queues.push(queue);
    }
    runtime.block_on(async move {
        let accept = async {
            let mut next = 0;
            loop {
                match listener.accept().await {
                    Ok((tcp, _)) => {
                        let Some(ticket) = registry.admit_or_refuse(&tcp) else {
                            continue;
                        };
                        // Re-registered with the worker's own reactor there.
                        if let Ok(tcp) = tcp.into_std() {
                            let _ = queues[next % queues.len()].send((tcp, ticket));
                            next += 1;
                        }
                    }
                    // Out of descriptors and the like: back off, as axum's own listener does.
                    Err(err) => {
                        tracing::warn!("accept failed: {err}");
                        tokio::time::sleep(Duration::from_millis(50)).await;
                    }
                }
            }
        };
        tokio::select! {
            () = accept => {}
            () = shutdown => {}
        }
        // Leaving here drops the listener (new connections are refused from now on) and the
        // queues (the workers take no more).
        let _ = stop.send(true);
    });
    let mut result = Ok(());
    for handle in handles {
        match handle.join() {
            Ok(Ok(())) => {}
            Ok(Err(err)) => result = Err(err),
            Err(_) => result = Err(std::io::Error::other("a worker thread panicked")),
        }
    }
    result
}

/// One worker: a single-threaded runtime serving `router` on the connections handed to it
/// (each under the registry's timeouts) until the acceptor stops; then each connection closes
/// when idle or at the end of the grace period. Solves still running on its blocking pool
/// are left to stop on their own.
fn serve_connections(
    mut connections: tokio::sync::mpsc::UnboundedReceiver<Handed>,
    registry: Arc<Registry>,
    router: axum::Router,
    stopped: tokio::sync::watch::Receiver<bool>,
) -> std::io::Result<()> {
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()?;
    runtime.block_on(async move {
        let mut tasks = tokio::task::JoinSet::new();
        loop {
            tokio::select! {
                handed = connections.recv() => {
                    let Some((tcp, ticket)) = handed else { break };
                    match tokio::net::TcpStream::from_std(tcp) {
                        Ok(tcp) => {
                            let serve = registry.clone().serve(ticket, tcp, router.clone(), stopped.clone());
                            tasks.spawn(serve);
                        }
                        Err(err) => tracing::warn!("cannot take a connection: {err}"),
                    }
                }
                Some(_) = tasks.join_next() => {}
            }
        }
        while tasks.join_next().await.is_some() {}
    });
    runtime.shutdown_timeout(Duration::from_millis(100));
    Ok(())
}
