//! SIGTERM during load: requests already accepted complete, new connections are refused, and
//! the process exits 0. Drives the real binary.

use std::net::TcpListener;
use std::process::{Command, Stdio};
use std::time::Duration;

fn free_port() -> u16 {
    TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port()
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn sigterm_drains_in_flight_requests_and_exits_zero() {
    let port = free_port();
    let addr = format!("127.0.0.1:{port}");
    let mut child = Command::new(env!("CARGO_BIN_EXE_spinmodes"))
        .args([
            "serve",
            "--addr",
            &addr,
            "--max-concurrent-heavy",
            "2",
            "--max-queued-heavy",
            "16",
        ])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let client = reqwest::Client::new();
    let base = format!("http://{addr}");
    for _ in 0..100 {
        if client.get(format!("{base}/healthz")).send().await.is_ok() {
            break;
        }
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
    // Slow requests (hundreds of ms each) so that they are in flight when the signal comes.
    let in_flight: Vec<_> = (0..6)
        .map(|i| {
            let (client, base) = (client.clone(), base.clone());
            tokio::spawn(async move {
                let body = serde_json::json!({
                    "methods": [{"method": "pim", "nodes": 201 - i}],
                    "speed_ratios": (0..30).collect::<Vec<u32>>()
                });
                client
                    .post(format!("{base}/v1/frequencies"))
                    .json(&body)
                    .send()
                    .await
                    .map(|r| r.status().as_u16())
            })
        })
        .collect();
    tokio::time::sleep(Duration::from_millis(300)).await;
    let status = Command::new("kill")
        .args(["-TERM", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(status.success());
    let mut completed = 0;
    for h in in_flight {
        assert_eq!(
            h.await
                .unwrap()
                .expect("an accepted request must be answered"),
            200
        );
        completed += 1;
    }
    assert_eq!(completed, 6);
    // The listener is closed: new connections are refused.
    tokio::time::sleep(Duration::from_millis(100)).await;
    assert!(
        std::net::TcpStream::connect(&addr).is_err(),
        "new connections must be refused"
    );
    let exit = tokio::task::spawn_blocking(move || child.wait())
        .await
        .unwrap()
        .unwrap();
    assert!(exit.success(), "exit status {exit:?}");
}
