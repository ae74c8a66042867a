//! `POST /v1/batch`: one `/v1/frequencies` request per NDJSON line, answered as a stream of
//! one line per request line, in input order, as the answers are ready.
//!
//! The body is read as it arrives and split into lines; lines go to the solver pool
//! ([`rayon`], every core) [`LINES_PER_PIECE`] at a time, and at most [`PIECES_IN_FLIGHT`]
//! pieces are solving or waiting to be sent: when the client reads slowly, the reader stops
//! reading the body, so memory stays bounded whatever the batch's length. The whole batch
//! runs under one [`Meter`] (`max_batch_work`, `batch_timeout_seconds`), cancelled when the
//! answer is dropped (the client went away). Lines numbered from 1 as an editor counts them;
//! blank lines are skipped.

use std::convert::Infallible;
use std::sync::Arc;
use std::time::{Duration, Instant};

use axum::body::{Body, Bytes};
use axum::extract::State;
use axum::http::{HeaderMap, StatusCode};
use axum::response::Response;
use futures_util::StreamExt;
use tokio::sync::{mpsc, oneshot};

use crate::api::csv;
use crate::api::error::ApiError;
use crate::api::json_body::{media_type, parse_json};
use crate::api::limits::Limits;
use crate::api::negotiate::{Format, negotiate, respond};
use crate::api::requests::{StudyRequest, frequencies};
use crate::api::response::FrequencyResponse;
use crate::api::state::{AppState, CancelOnDrop};
use spinmodes_model::cache::ModelCache;
use spinmodes_model::work::Meter;

/// The route.
pub const PATH: &str = "/v1/batch";

/// The request body's media type.
pub const NDJSON: &str = "application/x-ndjson";

/// Lines handed to the pool at once (fewer when the body's data at hand ends sooner, so that
/// the first answers leave early).
pub const LINES_PER_PIECE: usize = 32;

/// Pieces solving or solved and not yet sent: with [`LINES_PER_PIECE`], at most this many
/// lines' answers are held in memory per batch.
pub const PIECES_IN_FLIGHT: usize = 8;

/// Starts the stream: 415 unless the body is NDJSON, 406 unless the client takes NDJSON or
/// CSV; every other error is a line of the answer.
pub async fn handle(
    State(state): State<AppState>,
    headers: HeaderMap,
    body: Body,
) -> Result<Response, ApiError> {
    if media_type(&headers).as_deref() != Some(NDJSON) {
        return Err(ApiError::new(
            StatusCode::UNSUPPORTED_MEDIA_TYPE,
            "unsupported-media-type",
            format!("the batch body is {NDJSON}: one /v1/frequencies request per line"),
        ));
    }
    let format = negotiate(&headers, &[Format::Ndjson, Format::Csv])?;
    let limits = &state.limits;
    let meter = Meter::new(
        limits.service.max_batch_work,
        Some(Instant::now() + Duration::from_secs_f64(limits.service.batch_timeout_seconds)),
    );
    let (pieces, answers) = mpsc::channel::<oneshot::Receiver<Bytes>>(PIECES_IN_FLIGHT);
    tokio::spawn(read_lines(
        body,
        pieces,
        state.clone(),
        meter.clone(),
        format,
    ));
    let cancel = CancelOnDrop(meter);
    let header = (format == Format::Csv).then(|| Bytes::from(csv::batch_header()));
    let stream = futures_util::stream::unfold(
        (header, answers, cancel),
        |(header, mut answers, cancel)| async move {
            if let Some(header) = header {
                return Some((Ok::<_, Infallible>(header), (None, answers, cancel)));
            }
            let bytes = answers.recv().await?.await.ok()?;
            Some((Ok(bytes), (None, answers, cancel)))
        },
    );
    Ok(respond(format, Body::from_stream(stream)))
}

/// One line as read: its number and bytes, or the error it already has.
type Line = (usize, Result<Vec<u8>, ApiError>);

/// Reads the body, splits it into lines and hands them on in pieces; stops at the end of the
/// body, at `max_batch_lines`, at a read error or stall, or when the answer is dropped.
async fn read_lines(
    body: Body,
    pieces: mpsc::Sender<oneshot::Receiver<Bytes>>,
    state: AppState,
    meter: Arc<Meter>,
    format: Format,
) {
    let limits = &state.limits;
    let stall = Duration::from_secs_f64(limits.service.body_timeout_seconds);
    let mut data = body.into_data_stream();
    let (mut pending, mut piece): (Vec<u8>, Vec<Line>) = (Vec::new(), Vec::new());
    // The line being read is longer than a request body may be: skip to its end.
    let mut skipping = false;
    let mut number = 0usize;
    let mut last = false;
    while !last {
        match tokio::time::timeout(stall, data.next()).await {
            Err(_) => {
                let detail = format!(
                    "no more of the batch arrived within {} s",
                    stall.as_secs_f64()
                );
                let error = ApiError::new(StatusCode::REQUEST_TIMEOUT, "body-timeout", detail);
                piece.push((number + 1, Err(error)));
                last = true;
            }
            Ok(Some(Err(err))) => {
                let detail = format!("reading the batch failed: {err}");
                let error = ApiError::new(StatusCode::BAD_REQUEST, "body-read-failed", detail);
                piece.push((number + 1, Err(error)));
                last = true;
            }
            Ok(None) => {
                // The last line needs no newline.
                if !skipping && !pending.is_empty() {
                    number += 1;
                    take(&mut piece, number, std::mem::take(&mut pending));
                }
                last = true;
            }
            Ok(Some(Ok(chunk))) => {
                let mut rest: &[u8] = &chunk;
                while let Some(end) = rest.iter().position(|&b| b == b'\n') {
                    let (head, tail) = rest.split_at(end);
                    rest = &tail[1..];
                    number += 1;
                    if skipping {
                        skipping = false;
                        piece.push((number, Err(line_too_long(limits))));
                    } else {
                        pending.extend_from_slice(head);
                        take(&mut piece, number, std::mem::take(&mut pending));
                    }
                    if number > limits.service.max_batch_lines {
                        piece.pop();
                        piece.push((number, Err(too_many_lines(limits))));
                        last = true;
                        break;
                    }
                    if piece.len() >= LINES_PER_PIECE
                        && !hand_on(&mut piece, &pieces, &state, &meter, format).await
                    {
                        return;
                    }
                }
                if !last && !skipping {
                    pending.extend_from_slice(rest);
                    if pending.len() > limits.service.max_body_bytes {
                        pending = Vec::new();
                        skipping = true;
                    }
                }
            }
        }
        // Whatever is at hand goes now: the first answers need not wait for a full piece.
        if !piece.is_empty() && !hand_on(&mut piece, &pieces, &state, &meter, format).await {
            return;
        }
    }
}

/// Adds a line unless it is blank.
fn take(piece: &mut Vec<Line>, number: usize, bytes: Vec<u8>) {
    if !bytes.iter().all(u8::is_ascii_whitespace) {
        piece.push((number, Ok(bytes)));
    }
}

fn line_too_long(limits: &Limits) -> ApiError {
    ApiError::new(
        StatusCode::PAYLOAD_TOO_LARGE,
        "body-too-large",
        format!(
            "a line is one request body: at most max_body_bytes = {} bytes",
            limits.service.max_body_bytes
        ),
    )
}

fn too_many_lines(limits: &Limits) -> ApiError {
    ApiError::too_much_work(
        "",
        format!(
            "a batch has at most max_batch_lines = {} lines; the rest was not read",
            limits.service.max_batch_lines
        ),
    )
}

/// Queues the piece's answer (in order) and solves it on the pool; `false` when the answer is
/// gone (the client left).
async fn hand_on(
    piece: &mut Vec<Line>,
    pieces: &mpsc::Sender<oneshot::Receiver<Bytes>>,
    state: &AppState,
    meter: &Arc<Meter>,
    format: Format,
) -> bool {
    let lines = std::mem::take(piece);
    let (answer, receiver) = oneshot::channel();
    if pieces.send(receiver).await.is_err() {
        return false;
    }
    let (state, meter) = (state.clone(), meter.clone());
    rayon::spawn(move || {
        let bytes = spinmodes_model::work::within(&meter, || {
            let mut out = Vec::new();
            for (number, line) in lines {
                let solved = line.and_then(|b| solve_line(&b, &state.cache, &state.limits));
                write_line(&mut out, number, solved, format);
            }
            out
        });
        let _ = answer.send(Bytes::from(bytes));
    });
    true
}

/// One line: parsed and validated as a `/v1/frequencies` body, solved.
fn solve_line(
    bytes: &[u8],
    cache: &ModelCache,
    limits: &Limits,
) -> Result<FrequencyResponse, ApiError> {
    let request: StudyRequest = parse_json(bytes)?;
    crate::api::handlers::frequencies::answer(&frequencies::study(&request, limits)?, cache)
}

/// Appends a line's answer: `{"line", "status", "body"}` or `{"line", "status", "problem"}`
/// (NDJSON), or its CSV records.
fn write_line(
    out: &mut Vec<u8>,
    number: usize,
    answer: Result<FrequencyResponse, ApiError>,
    format: Format,
) {
    match (format, answer) {
        (Format::Csv, answer) => {
            out.extend_from_slice(csv::batch_records(number, &answer).as_bytes())
        }
        (_, Ok(response)) => {
            let start = out.len();
            out.extend_from_slice(
                format!("{{\"line\":{number},\"status\":200,\"body\":").as_bytes(),
            );
            match response.write_json(out) {
                Ok(()) => out.extend_from_slice(b"}\n"),
                Err(err) => {
                    out.truncate(start);
                    let problem = crate::api::handlers::encoding_failed(&err);
                    write_line(out, number, Err(problem), format);
                }
            }
        }
        (_, Err(problem)) => {
            out.extend_from_slice(
                format!(
                    "{{\"line\":{number},\"status\":{},\"problem\":",
                    problem.status.as_u16()
                )
                .as_bytes(),
            );
            out.extend_from_slice(&problem.body());
            out.extend_from_slice(b"}\n");
        }
    }
}
