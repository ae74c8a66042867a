//! `POST /v1/batch` (issue 15 item 2): one `/v1/frequencies` body per NDJSON line, answered
//! line for line in input order; bad lines fail alone; CSV in long form; limits; backpressure.

use serde_json::{Value, json};
use spinmodes::api::AppState;
use spinmodes::api::limits::{Limits, ServiceLimits};
use tokio::io::{AsyncReadExt, AsyncWriteExt};

use crate::server::{Server, assert_conforms};

async fn batch(s: &Server, accept: &str, body: String) -> (u16, String, String) {
    let r = s
        .client
        .post(s.url("/v1/batch"))
        .header("content-type", "application/x-ndjson")
        .header("accept", accept)
        .body(body)
        .send()
        .await
        .unwrap();
    let status = r.status().as_u16();
    let ct = r
        .headers()
        .get("content-type")
        .map(|v| v.to_str().unwrap().to_string())
        .unwrap_or_default();
    (status, ct, r.text().await.unwrap())
}

fn tables_without_cache(answer: &Value) -> Value {
    let mut tables = answer["tables"].clone();
    for t in tables.as_array_mut().unwrap() {
        t.as_object_mut().unwrap().remove("cache");
    }
    tables
}

/// Every line answered once, in order, numbered as an editor numbers it; a good line's body is
/// the `/v1/frequencies` answer to the same body; a malformed line is its 400, an invalid one
/// its 422 with the pointer; a blank line is skipped; the last line needs no newline.
#[tokio::test]
async fn each_line_is_answered_in_order_and_bad_lines_fail_alone() {
    let s = Server::start().await;
    let good = [
        json!({}),
        json!({"speed_ratios": [0, 3], "methods": [{"method": "fem", "elements": 30}]}),
        json!({"bending": "flapwise", "num_frequencies": 2}),
    ];
    let body = format!(
        "{}\n{}\nnot json\n\n{}\n{{\"num_frequencies\": 0}}\n{}",
        good[0],
        good[1],
        good[2],
        json!({"speed_ratios": [7]})
    );
    let (status, ct, text) = batch(&s, "application/x-ndjson", body).await;
    assert_eq!(status, 200, "{text}");
    assert_eq!(ct, "application/x-ndjson");
    let lines: Vec<Value> = text
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    let numbers: Vec<u64> = lines.iter().map(|l| l["line"].as_u64().unwrap()).collect();
    assert_eq!(numbers, [1, 2, 3, 5, 6, 7]);
    let statuses: Vec<u64> = lines
        .iter()
        .map(|l| l["status"].as_u64().unwrap())
        .collect();
    assert_eq!(statuses, [200, 200, 400, 200, 422, 200]);
    assert_eq!(lines[2]["problem"]["status"], 400);
    assert_eq!(lines[4]["problem"]["pointer"], "/num_frequencies");
    for (line, request) in [
        (&lines[0], &good[0]),
        (&lines[1], &good[1]),
        (&lines[3], &good[2]),
    ] {
        assert_conforms("FrequencyResponse", &line["body"]);
        let (_, single) = s.post("/v1/frequencies", request).await;
        assert_eq!(
            tables_without_cache(&line["body"]),
            tables_without_cache(&single)
        );
        assert_eq!(line["body"]["parameters"], single["parameters"]);
    }
}

/// `Accept: text/csv`: one CSV, a header and one record per line, method, speed and mode; the
/// numbers are the JSON's; an error line carries its status and detail.
#[tokio::test]
async fn the_csv_form_is_one_long_table_with_a_line_column() {
    let s = Server::start().await;
    let body = format!("{}\n{{\"methods\": 3}}\n", json!({"speed_ratios": [0, 5]}));
    let (status, ct, text) = batch(&s, "text/csv", body).await;
    assert_eq!(status, 200, "{text}");
    assert_eq!(ct, "text/csv; charset=utf-8");
    let mut reader = csv::Reader::from_reader(text.as_bytes());
    let header: Vec<String> = reader.headers().unwrap().iter().map(String::from).collect();
    assert_eq!(header, spinmodes::api::csv::BATCH_COLUMNS);
    let records: Vec<csv::StringRecord> = reader.records().map(|r| r.unwrap()).collect();
    let (_, single) = s
        .post("/v1/frequencies", &json!({"speed_ratios": [0, 5]}))
        .await;
    let mut expected = 0;
    for table in single["tables"].as_array().unwrap() {
        for row in table["rows"].as_array().unwrap() {
            for (m, f) in row["frequencies_hz"].as_array().unwrap().iter().enumerate() {
                let r = &records[expected];
                assert_eq!(
                    (&r[0], &r[1], &r[2]),
                    ("1", "200", table["method"].as_str().unwrap())
                );
                assert_eq!(r[8].parse::<usize>().unwrap(), m + 1);
                assert_eq!(r[11].parse::<f64>().unwrap(), f.as_f64().unwrap());
                expected += 1;
            }
        }
    }
    assert_eq!(records.len(), expected + 1);
    let error = &records[expected];
    assert_eq!((&error[0], &error[1]), ("2", "422"));
    assert!(error[12].contains("/methods"), "{:?}", error);
}

/// 415 for a body that is not NDJSON; the line past `max_batch_lines` is a 422 and nothing
/// after it is read or answered.
#[tokio::test]
async fn the_batch_limits_are_enforced_with_clear_errors() {
    let limits = Limits {
        service: ServiceLimits {
            max_batch_lines: 3,
            ..ServiceLimits::default()
        },
        ..Limits::default()
    };
    let s = Server::with(AppState::new(16 << 20, limits)).await;
    let (status, _, problem) = s.post_raw("/v1/batch", "application/json", "{}").await;
    assert_eq!(status, 415, "{problem}");
    let (status, _, text) = batch(&s, "*/*", "{}\n".repeat(10)).await;
    assert_eq!(status, 200);
    let lines: Vec<Value> = text
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 4, "{text}");
    assert_eq!(lines[3]["line"], 4);
    assert_eq!(lines[3]["status"], 422);
    assert!(
        lines[3]["problem"]["detail"]
            .as_str()
            .unwrap()
            .contains("max_batch_lines = 3")
    );
}

/// A client that sends a long batch and never reads the answer: the server stops reading the
/// body once its few pieces in flight and the socket buffers are full, so the client's writes
/// stall after a bounded amount (memory does not grow with the batch).
#[tokio::test]
async fn a_client_that_does_not_read_stops_the_reading() {
    let s = Server::start().await;
    let addr = s.base.trim_start_matches("http://").to_string();
    let mut socket = tokio::net::TcpStream::connect(&addr).await.unwrap();
    socket
        .write_all(
            b"POST /v1/batch HTTP/1.1\r\nhost: x\r\ncontent-type: application/x-ndjson\r\n\
              transfer-encoding: chunked\r\n\r\n",
        )
        .await
        .unwrap();
    // 64 KiB of lines per chunk, each a default table (an answer ~190 times its line).
    let line = "{\"speed_ratios\": [1, 2, 3, 4, 5, 10, 20]}\n";
    let lines = line.repeat(65536 / line.len());
    let chunk = format!("{:x}\r\n{lines}\r\n", lines.len());
    let mut sent = 0usize;
    let stalled = loop {
        let write = socket.write_all(chunk.as_bytes());
        match tokio::time::timeout(std::time::Duration::from_secs(2), write).await {
            Ok(result) => {
                result.unwrap();
                sent += lines.len();
            }
            Err(_) => break true,
        }
        if sent > 256 << 20 {
            break false;
        }
    };
    assert!(
        stalled,
        "{sent} bytes of batch read without its answers being read"
    );
    // Bounded: kernel buffers both ways plus the pieces in flight.
    assert!(sent < 64 << 20, "{sent} bytes read before the stall");
    // The answers are there to read, in order.
    let mut head = vec![0; 4096];
    let n = socket.read(&mut head).await.unwrap();
    let text = String::from_utf8_lossy(&head[..n]);
    assert!(text.starts_with("HTTP/1.1 200"), "{text}");
    assert!(text.contains("{\"line\":1,\"status\":200"), "{text}");
    eprintln!("stalled after {sent} bytes of body");
}
