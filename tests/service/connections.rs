//! The connection layer against hostile clients (issue 13, items 4–6 and 10): slow-loris
//! heads, idle keep-alive connections, the connection cap, clients that never read their
//! answer, a 413 for a client that writes its whole body first, and shutdown with a deadline.
//! Each test failed on the build before this layer (axum::serve, no timer, no cap).

use std::time::{Duration, Instant};

use spinmodes::api::AppState;
use spinmodes::api::limits::Limits;
use tokio::io::{AsyncReadExt, AsyncWriteExt};
use tokio::net::TcpStream;

use crate::server::Server;

async fn connect(s: &Server) -> TcpStream {
    TcpStream::connect(s.base.trim_start_matches("http://"))
        .await
        .unwrap()
}

/// Reads until the server closes the connection or `within` passes; returns what came and
/// whether it closed.
async fn read_until_closed(stream: &mut TcpStream, within: Duration) -> (String, bool) {
    let mut got = Vec::new();
    let mut buf = [0u8; 65536];
    let deadline = tokio::time::Instant::now() + within;
    loop {
        match tokio::time::timeout_at(deadline, stream.read(&mut buf)).await {
            Ok(Ok(0)) | Ok(Err(_)) => return (String::from_utf8_lossy(&got).into_owned(), true),
            Ok(Ok(n)) => got.extend_from_slice(&buf[..n]),
            Err(_) => return (String::from_utf8_lossy(&got).into_owned(), false),
        }
    }
}

fn limits(f: impl FnOnce(&mut Limits)) -> Limits {
    let mut l = Limits::default();
    f(&mut l);
    l
}

async fn healthy(s: &Server) {
    let r = s.client.get(s.url("/healthz")).send().await.unwrap();
    assert_eq!(r.status(), 200);
}

const HEALTH: &[u8] = b"GET /healthz HTTP/1.1\r\nhost: x\r\n\r\n";

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_slow_loris_head_is_closed_at_the_header_read_timeout() {
    let s = Server::with(AppState::new(
        1 << 20,
        limits(|l| l.service.header_read_timeout_seconds = 0.5),
    ))
    .await;
    let mut loris = connect(&s).await;
    let start = Instant::now();
    let mut closed_after = None;
    // One header byte every 100 ms: never a whole head.
    for byte in b"GET /healthz HTTP/1.1\r\nhost: x\r\nx-slow: "
        .iter()
        .cycle()
        .take(100)
    {
        if loris.write_all(&[*byte]).await.is_err() {
            closed_after = Some(start.elapsed());
            break;
        }
        let mut probe = [0u8; 1];
        if let Ok(Ok(0)) =
            tokio::time::timeout(Duration::from_millis(100), loris.read(&mut probe)).await
        {
            closed_after = Some(start.elapsed());
            break;
        }
    }
    let closed_after = closed_after.expect("the slow-loris connection was never closed");
    assert!(
        closed_after < Duration::from_secs(3),
        "closed after {closed_after:?}"
    );
    healthy(&s).await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_idle_keep_alive_connection_is_closed_at_the_idle_timeout_not_before() {
    let s = Server::with(AppState::new(
        1 << 20,
        limits(|l| {
            l.service.idle_timeout_seconds = 1.0;
            l.service.header_read_timeout_seconds = 0.2;
        }),
    ))
    .await;
    let mut kept = connect(&s).await;
    kept.write_all(HEALTH).await.unwrap();
    let (answer, closed) = read_until_closed(&mut kept, Duration::from_millis(400)).await;
    assert!(answer.starts_with("HTTP/1.1 200"), "{answer}");
    assert!(
        !closed,
        "idle for 0.4 s of a 1 s idle timeout (header-read is 0.2 s)"
    );
    // Still usable after more than the header-read timeout of idleness.
    kept.write_all(HEALTH).await.unwrap();
    let (answer, closed) = read_until_closed(&mut kept, Duration::from_millis(300)).await;
    assert!(answer.starts_with("HTTP/1.1 200") && !closed, "{answer}");
    let (_, closed) = read_until_closed(&mut kept, Duration::from_secs(3)).await;
    assert!(closed, "idle past the idle timeout");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn past_the_cap_the_oldest_idle_connection_makes_room() {
    let s = Server::with(AppState::new(
        1 << 20,
        limits(|l| l.service.max_connections = 4),
    ))
    .await;
    let mut idle = Vec::new();
    for _ in 0..4 {
        let mut c = connect(&s).await;
        c.write_all(HEALTH).await.unwrap();
        let (answer, _) = read_until_closed(&mut c, Duration::from_millis(200)).await;
        assert!(answer.starts_with("HTTP/1.1 200"));
        idle.push(c);
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
    // A fifth client is served; the first (idle the longest) is closed to make room.
    healthy(&s).await;
    let (_, closed) = read_until_closed(&mut idle[0], Duration::from_secs(2)).await;
    assert!(closed, "the oldest idle connection was closed");
    // Held idle connections cannot lock clients out: many more come and are served.
    for _ in 0..20 {
        healthy(&s).await;
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn past_the_cap_with_every_connection_busy_a_newcomer_gets_503() {
    let s = Server::with(AppState::new(
        1 << 20,
        limits(|l| {
            l.service.max_connections = 2;
            l.service.body_timeout_seconds = 5.0;
        }),
    ))
    .await;
    // Two connections mid-request: heads sent, bodies still to come.
    let mut busy = Vec::new();
    for _ in 0..2 {
        let mut c = connect(&s).await;
        c.write_all(
            b"POST /v1/frequencies HTTP/1.1\r\nhost: x\r\ncontent-type: application/json\r\n\
              content-length: 10\r\n\r\n{",
        )
        .await
        .unwrap();
        busy.push(c);
    }
    tokio::time::sleep(Duration::from_millis(200)).await;
    let mut newcomer = connect(&s).await;
    let (answer, closed) = read_until_closed(&mut newcomer, Duration::from_secs(2)).await;
    assert!(answer.starts_with("HTTP/1.1 503"), "{answer}");
    assert!(answer.contains("application/problem+json") && answer.contains("retry-after: 1"));
    assert!(closed);
    // The busy ones finish their requests.
    for c in &mut busy {
        c.write_all(b"}        ").await.unwrap();
        let (answer, _) = read_until_closed(c, Duration::from_millis(500)).await;
        assert!(answer.starts_with("HTTP/1.1 200"), "{answer}");
    }
}

/// A client that writes a whole oversized body before reading (as Python's urllib does) reads
/// the 413, not a reset connection, and the connection stays usable.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_413_reaches_a_client_that_writes_its_whole_body_first() {
    let s = Server::start().await;
    let body = vec![b' '; 3 << 20];
    let mut c = connect(&s).await;
    let head = format!(
        "POST /v1/frequencies HTTP/1.1\r\nhost: x\r\ncontent-type: application/json\r\n\
         content-length: {}\r\n\r\n",
        body.len()
    );
    c.write_all(head.as_bytes()).await.unwrap();
    c.write_all(&body).await.expect("the server reads the body");
    let (answer, _) = read_until_closed(&mut c, Duration::from_millis(500)).await;
    assert!(answer.starts_with("HTTP/1.1 413"), "{answer}");
    assert!(
        answer.contains("exceeds the limit of 1048576 bytes"),
        "{answer}"
    );
    c.write_all(HEALTH).await.unwrap();
    let (answer, _) = read_until_closed(&mut c, Duration::from_millis(500)).await;
    assert!(answer.starts_with("HTTP/1.1 200"), "kept alive: {answer}");
}

/// A large `/v1/mode-shapes` answer: a million values, about 20 MB of JSON (the limits allow
/// twice as many).
fn largest_mode_shape_request() -> serde_json::Value {
    serde_json::json!({
        "dimensionless": {"nu": 1},
        "methods": [{"method": "fem", "elements": 400}, {"method": "fem", "elements": 401}],
        "speed_ratios": [0, 1, 2, 3, 4, 5, 6, 7, 8, 9],
        "num_frequencies": 50,
        "mode_shape_stations": 1001
    })
}

/// Clients that never read a large answer (about 20 MB): the stalled connections are closed
/// at the write timeout and the answers' bytes come back; with a bound below one answer, the
/// answer is refused 503 instead of being held.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn answers_waiting_for_clients_that_never_read_are_timed_out_and_bounded() {
    let body = serde_json::to_vec(&largest_mode_shape_request()).unwrap();
    let head = format!(
        "POST /v1/mode-shapes HTTP/1.1\r\nhost: x\r\ncontent-type: application/json\r\n\
         content-length: {}\r\n\r\n",
        body.len()
    );
    let state = AppState::new(
        64 << 20,
        limits(|l| {
            l.service.write_timeout_seconds = 1.0;
            l.service.request_timeout_seconds = 120.0;
        }),
    );
    let pending = state.pending.clone();
    let s = Server::with(state).await;
    let (status, _, answer) = s
        .post_raw("/v1/mode-shapes", "application/json", body.clone())
        .await;
    assert_eq!(status, 200, "{answer}");
    let mut readers = Vec::new();
    for _ in 0..3 {
        let mut c = connect(&s).await;
        c.write_all(head.as_bytes()).await.unwrap();
        c.write_all(&body).await.unwrap();
        readers.push(c);
    }
    let mut peak = 0;
    let start = Instant::now();
    while start.elapsed() < Duration::from_secs(120) {
        peak = peak.max(pending.pending());
        if peak > 0 && pending.pending() == 0 {
            break;
        }
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
    assert!(peak > 10 << 20, "a large answer was pending: {peak} bytes");
    assert_eq!(
        pending.pending(),
        0,
        "the write timeout freed every stalled answer"
    );
    for c in &mut readers {
        let mut head = [0u8; 12];
        c.read_exact(&mut head).await.unwrap();
        assert_eq!(&head, b"HTTP/1.1 200");
    }
    healthy(&s).await;

    let s = Server::with(AppState::new(
        64 << 20,
        limits(|l| l.service.max_pending_response_bytes = 1 << 20),
    ))
    .await;
    let (status, _, problem) = s
        .post_raw("/v1/mode-shapes", "application/json", body)
        .await;
    assert_eq!(status, 503, "{problem}");
    let detail = problem["detail"].as_str().unwrap();
    assert!(
        detail.contains("would pass the bound on answers waiting"),
        "{detail}"
    );
}
