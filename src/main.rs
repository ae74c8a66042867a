//! `spinmodes`: the HTTP service (`spinmodes serve`, the default) and a one-shot solver for
//! scripts (`spinmodes solve FILE|-`). Both call the same library functions.

use std::io::Read;
use std::net::SocketAddr;
use std::process::ExitCode;

use axum::serve::ListenerExt;
use clap::{Parser, Subcommand, ValueEnum};
use spinmodes::api::compute::{render_text, solve_study};
use spinmodes::api::error::parse_json;
use spinmodes::api::limits::Limits;
use spinmodes::api::request::FrequencyRequest;
use spinmodes::api::{AppState, app};
use spinmodes::cache::ModelCache;

/// mimalloc instead of the system allocator: a request allocates and frees many small buffers
/// (request, response, JSON), and glibc's malloc was 8 % of the server's time under load
/// (bench/README.md).
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

#[derive(Parser)]
#[command(
    name = "spinmodes",
    version,
    about = "Natural frequencies of rotating FGM cantilever beams (AMM, FEM, PIM)"
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
    #[command(flatten)]
    serve: ServeArgs,
}

#[derive(Subcommand)]
enum Command {
    /// Run the HTTP service (the default).
    Serve(ServeArgs),
    /// Solve one request body (the JSON of POST /v1/frequencies) and print the tables.
    Solve(SolveArgs),
}

#[derive(Clone, Copy, ValueEnum)]
enum LogFormat {
    Text,
    Json,
}

#[derive(clap::Args, Clone)]
struct ServeArgs {
    /// Address to listen on.
    #[arg(long, env = "SPINMODES_ADDR", default_value = "127.0.0.1:8080")]
    addr: SocketAddr,
    /// Bound on the matrix cache, bytes.
    #[arg(long, env = "SPINMODES_CACHE_BYTES", default_value_t = 256 << 20)]
    cache_bytes: u64,
    /// Log format.
    #[arg(long, env = "SPINMODES_LOG_FORMAT", value_enum, default_value = "text")]
    log_format: LogFormat,
    /// Largest request body, bytes.
    #[arg(long, env = "SPINMODES_MAX_BODY_BYTES", default_value_t = Limits::default().max_body_bytes)]
    max_body_bytes: usize,
    /// Time limit per request, seconds.
    #[arg(long, env = "SPINMODES_REQUEST_TIMEOUT", default_value_t = Limits::default().request_timeout_seconds)]
    request_timeout: f64,
    /// Time limit for the request body to arrive, seconds.
    #[arg(long, env = "SPINMODES_BODY_TIMEOUT", default_value_t = Limits::default().body_timeout_seconds)]
    body_timeout: f64,
    /// Most speeds per request.
    #[arg(long, env = "SPINMODES_MAX_SPEEDS", default_value_t = Limits::default().max_speeds)]
    max_speeds: usize,
    /// Largest total work per request, Σ speeds × cost per speed (see `GET /v1/methods`).
    #[arg(long, env = "SPINMODES_MAX_WORK", default_value_t = Limits::default().max_work)]
    max_work: f64,
    /// Async worker threads (0: one per core). Heavy requests run on a separate blocking pool.
    #[arg(long, env = "SPINMODES_WORKERS", default_value_t = 0)]
    workers: usize,
    /// Heavy requests solved at once.
    #[arg(long, env = "SPINMODES_MAX_CONCURRENT_HEAVY", default_value_t = Limits::default().max_concurrent_heavy)]
    max_concurrent_heavy: usize,
    /// Heavy requests that may wait for a slot before 503.
    #[arg(long, env = "SPINMODES_MAX_QUEUED_HEAVY", default_value_t = Limits::default().max_queued_heavy)]
    max_queued_heavy: usize,
}

impl ServeArgs {
    fn limits(&self) -> Limits {
        Limits {
            max_body_bytes: self.max_body_bytes,
            request_timeout_seconds: self.request_timeout,
            body_timeout_seconds: self.body_timeout,
            max_speeds: self.max_speeds,
            max_work: self.max_work,
            max_concurrent_heavy: self.max_concurrent_heavy.max(1),
            max_queued_heavy: self.max_queued_heavy,
            ..Limits::default()
        }
    }
}

#[derive(clap::Args)]
struct SolveArgs {
    /// Request file, or `-` for standard input (default).
    #[arg(default_value = "-")]
    file: String,
    /// Print the JSON response body instead of text tables.
    #[arg(long)]
    json: bool,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match cli.command {
        Some(Command::Solve(args)) => solve(args),
        Some(Command::Serve(args)) => serve(args),
        None => serve(cli.serve),
    }
}

fn solve(args: SolveArgs) -> ExitCode {
    let mut body = Vec::new();
    let read = if args.file == "-" {
        std::io::stdin().read_to_end(&mut body).map(|_| ())
    } else {
        std::fs::read(&args.file).map(|b| body = b)
    };
    if let Err(err) = read {
        eprintln!("spinmodes: cannot read {}: {err}", args.file);
        return ExitCode::from(2);
    }
    if body.iter().all(u8::is_ascii_whitespace) {
        body = b"{}".to_vec();
    }
    let limits = Limits::default();
    let result = parse_json::<FrequencyRequest>(&body)
        .and_then(|request| request.validate(&limits))
        .and_then(|study| solve_study(&study, &ModelCache::new(0)));
    match result {
        Ok(response) => {
            if args.json {
                println!(
                    "{}",
                    serde_json::to_string_pretty(&response).unwrap_or_default()
                );
            } else {
                print!("{}", render_text(&response));
            }
            ExitCode::SUCCESS
        }
        Err(err) => {
            eprintln!("spinmodes: {} ({})", err.detail, err.status);
            ExitCode::from(1)
        }
    }
}

fn serve(args: ServeArgs) -> ExitCode {
    let filter = tracing_subscriber::EnvFilter::try_from_default_env()
        .unwrap_or_else(|_| tracing_subscriber::EnvFilter::new("info,tower_http=info"));
    // Log lines go through a channel to a writer thread that batches them into one write per
    // burst (a write per request line cost about a tenth of the throughput under load); the
    // guard flushes what is left when the server stops. Not lossy: a full channel blocks.
    let (writer, _log_guard) = tracing_appender::non_blocking::NonBlockingBuilder::default()
        .lossy(false)
        .thread_name("spinmodes-log")
        .finish(std::io::BufWriter::new(std::io::stdout()));
    let builder = tracing_subscriber::fmt()
        .with_env_filter(filter)
        .with_writer(writer)
        .with_ansi(std::io::IsTerminal::is_terminal(&std::io::stdout()));
    match args.log_format {
        LogFormat::Json => builder.json().init(),
        LogFormat::Text => builder.init(),
    }
    let mut builder = tokio::runtime::Builder::new_multi_thread();
    if args.workers > 0 {
        builder.worker_threads(args.workers);
    }
    let runtime = match builder.enable_all().build() {
        Ok(rt) => rt,
        Err(err) => {
            eprintln!("spinmodes: cannot start the runtime: {err}");
            return ExitCode::FAILURE;
        }
    };
    runtime.block_on(async move {
        let listener = match tokio::net::TcpListener::bind(args.addr).await {
            Ok(l) => l,
            Err(err) => {
                tracing::error!(addr = %args.addr, "cannot bind: {err}");
                return ExitCode::FAILURE;
            }
        };
        let state = AppState::new(args.cache_bytes, args.limits());
        tracing::info!(addr = %args.addr, "spinmodes listening");
        // Responses go out as soon as they are written (no Nagle delay behind an unacknowledged
        // segment of the previous response on a kept-alive connection).
        let listener = listener.tap_io(|tcp| {
            if let Err(err) = tcp.set_nodelay(true) {
                tracing::warn!("cannot set TCP_NODELAY: {err}");
            }
        });
        let served = axum::serve(listener, app(state))
            .with_graceful_shutdown(shutdown_signal())
            .await;
        match served {
            Ok(()) => {
                tracing::info!("shut down cleanly");
                ExitCode::SUCCESS
            }
            Err(err) => {
                tracing::error!("server error: {err}");
                ExitCode::FAILURE
            }
        }
    })
}

/// Resolves on SIGINT or SIGTERM; in-flight requests then finish before the process exits.
async fn shutdown_signal() {
    let interrupt = async {
        let _ = tokio::signal::ctrl_c().await;
    };
    #[cfg(unix)]
    let terminate = async {
        match tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate()) {
            Ok(mut s) => {
                s.recv().await;
            }
            Err(_) => std::future::pending::<()>().await,
        }
    };
    #[cfg(not(unix))]
    let terminate = std::future::pending::<()>();
    tokio::select! {
        () = interrupt => tracing::info!("SIGINT: shutting down"),
        () = terminate => tracing::info!("SIGTERM: shutting down"),
    }
}
