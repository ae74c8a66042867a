//! `spinmodes`: the HTTP service (`spinmodes serve`, the default) and a one-shot solver for
//! scripts (`spinmodes solve FILE|-`). Both call the same library functions.

use std::io::Read;
use std::net::SocketAddr;
use std::process::ExitCode;

use clap::{Parser, Subcommand, ValueEnum};
use spinmodes::api::connections::raise_open_file_limit;
use spinmodes::api::endpoints::frequencies::answer::FrequencyResponse;
use spinmodes::api::endpoints::frequencies::rules as frequencies;
use spinmodes::api::json_body::parse_json;
use spinmodes::api::limits::{Limits, ServiceLimits};
use spinmodes::api::requests::StudyRequest;
use spinmodes::api::serve::serve_blocking;
use spinmodes::api::{AppState, CorsPolicy};
use spinmodes_model::cache::ModelCache;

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
    /// Read a blade's ElastoDyn or BModes files and print the /v1/frequencies body (and what
    /// it leaves out) as POST /v1/import/… answers.
    #[command(subcommand)]
    Import(ImportCommand),
}

#[derive(Subcommand)]
enum ImportCommand {
    /// An OpenFAST ElastoDyn blade file.
    Elastodyn {
        /// The blade file.
        blade_file: String,
        /// The main ElastoDyn file (rotor speed, precone, pitch, radii, tip mass).
        #[arg(long)]
        main_file: Option<String>,
        /// TipRad (m), without a main file or to override it.
        #[arg(long)]
        tip_radius: Option<f64>,
        /// HubRad (m), likewise.
        #[arg(long)]
        hub_radius: Option<f64>,
    },
    /// An OpenFAST ElastoDyn tower file, with the main file and the blade file (the RNA on
    /// its top).
    ElastodynTower {
        /// The tower file.
        tower_file: String,
        /// The main ElastoDyn file (the tower's height, the nacelle, hub and rotor).
        main_file: String,
        /// The blade file (the blades' mass).
        blade_file: String,
    },
    /// A BModes main (.bmi) file and its section-properties file.
    Bmodes {
        /// The .bmi file.
        main_file: String,
        /// The section-properties file.
        section_properties_file: String,
    },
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
    #[arg(long, env = "SPINMODES_MAX_BODY_BYTES", default_value_t = Limits::default().service.max_body_bytes)]
    max_body_bytes: usize,
    /// Time limit per request, seconds.
    #[arg(long, env = "SPINMODES_REQUEST_TIMEOUT", default_value_t = Limits::default().service.request_timeout_seconds)]
    request_timeout: f64,
    /// Time limit for the request body to arrive, seconds.
    #[arg(long, env = "SPINMODES_BODY_TIMEOUT", default_value_t = Limits::default().service.body_timeout_seconds)]
    body_timeout: f64,
    /// Most speeds per request.
    #[arg(long, env = "SPINMODES_MAX_SPEEDS", default_value_t = Limits::default().service.max_speeds)]
    max_speeds: usize,
    /// Largest work estimate per request (README "Work"; see `GET /v1/methods`).
    #[arg(long, env = "SPINMODES_MAX_WORK", default_value_t = Limits::default().service.max_work)]
    max_work: f64,
    /// Worker threads, each a single-threaded runtime serving the connections handed to it
    /// round robin (0: one per core). Heavy requests run on a separate blocking pool.
    #[arg(long, env = "SPINMODES_WORKERS", default_value_t = 0)]
    workers: usize,
    /// Heavy requests solved at once.
    #[arg(long, env = "SPINMODES_MAX_CONCURRENT_HEAVY", default_value_t = Limits::default().service.max_concurrent_heavy)]
    max_concurrent_heavy: usize,
    /// Heavy requests that may wait for a slot before 503.
    #[arg(long, env = "SPINMODES_MAX_QUEUED_HEAVY", default_value_t = Limits::default().service.max_queued_heavy)]
    max_queued_heavy: usize,
    /// Time from a request's first byte to its last header line, seconds.
    #[arg(long, env = "SPINMODES_HEADER_READ_TIMEOUT", default_value_t = Limits::default().service.header_read_timeout_seconds)]
    header_read_timeout: f64,
    /// Time a kept-alive connection may stay idle, seconds.
    #[arg(long, env = "SPINMODES_IDLE_TIMEOUT", default_value_t = Limits::default().service.idle_timeout_seconds)]
    idle_timeout: f64,
    /// Time a connection may refuse every write (a client not reading), seconds.
    #[arg(long, env = "SPINMODES_WRITE_TIMEOUT", default_value_t = Limits::default().service.write_timeout_seconds)]
    write_timeout: f64,
    /// Most open connections (0: the default, lowered to keep an eighth of the open-file limit
    /// free; the soft limit is raised to the hard one at start).
    #[arg(long, env = "SPINMODES_MAX_CONNECTIONS", default_value_t = 0)]
    max_connections: usize,
    /// Largest sum of answers built and not yet sent, bytes.
    #[arg(long, env = "SPINMODES_MAX_PENDING_RESPONSE_BYTES", default_value_t = Limits::default().service.max_pending_response_bytes)]
    max_pending_response_bytes: usize,
    /// Most lines in one `/v1/batch` body.
    #[arg(long, env = "SPINMODES_MAX_BATCH_LINES", default_value_t = Limits::default().service.max_batch_lines)]
    max_batch_lines: usize,
    /// Largest total work of one batch (README "Work").
    #[arg(long, env = "SPINMODES_MAX_BATCH_WORK", default_value_t = Limits::default().service.max_batch_work)]
    max_batch_work: f64,
    /// Time limit of one batch, seconds.
    #[arg(long, env = "SPINMODES_BATCH_TIMEOUT", default_value_t = Limits::default().service.batch_timeout_seconds)]
    batch_timeout: f64,
    /// On SIGTERM, how long requests in flight may finish, seconds (default: the request
    /// time limit plus 5 s).
    #[arg(long, env = "SPINMODES_SHUTDOWN_GRACE")]
    shutdown_grace: Option<f64>,
    /// Origins browsers may call from (CORS): `*` any, `none` none, or a comma-separated list
    /// such as `https://a.example,https://b.example`.
    #[arg(long, env = "SPINMODES_CORS_ORIGINS", default_value = "*")]
    cors_origins: CorsPolicy,
}

impl ServeArgs {
    /// The limits in force; `open_files` is the process's open-file limit.
    fn limits(&self, open_files: u64) -> Limits {
        let cap = spinmodes::api::connections::default_max_connections(open_files);
        Limits {
            service: ServiceLimits {
                header_read_timeout_seconds: self.header_read_timeout,
                idle_timeout_seconds: self.idle_timeout,
                write_timeout_seconds: self.write_timeout,
                max_connections: match self.max_connections {
                    0 => cap.min(ServiceLimits::default().max_connections),
                    n => n,
                },
                max_pending_response_bytes: self.max_pending_response_bytes,
                shutdown_grace_seconds: self.shutdown_grace.unwrap_or(self.request_timeout + 5.0),
                max_body_bytes: self.max_body_bytes,
                request_timeout_seconds: self.request_timeout,
                body_timeout_seconds: self.body_timeout,
                max_speeds: self.max_speeds,
                max_work: self.max_work,
                max_concurrent_heavy: self.max_concurrent_heavy.max(1),
                max_queued_heavy: self.max_queued_heavy,
                max_batch_lines: self.max_batch_lines,
                max_batch_work: self.max_batch_work,
                batch_timeout_seconds: self.batch_timeout,
                ..ServiceLimits::default()
            },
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
        Some(Command::Import(command)) => import(command),
        Some(Command::Serve(args)) => serve(args),
        None => serve(cli.serve),
    }
}

/// `spinmodes import …`: the import endpoints' answer, printed as JSON.
fn import(command: ImportCommand) -> ExitCode {
    let read = |path: &str| {
        std::fs::read_to_string(path).map_err(|err| format!("spinmodes: cannot read {path}: {err}"))
    };
    let result = match command {
        ImportCommand::Elastodyn {
            blade_file,
            main_file,
            tip_radius,
            hub_radius,
        } => read(&blade_file).and_then(|blade| {
            let main = main_file.as_deref().map(read).transpose()?;
            spinmodes::import::elastodyn::import(spinmodes::import::elastodyn::ElastoDynFiles {
                blade_file: &blade,
                main_file: main.as_deref(),
                tip_radius,
                hub_radius,
            })
            .map_err(|e| format!("spinmodes: {e}"))
        }),
        ImportCommand::ElastodynTower {
            tower_file,
            main_file,
            blade_file,
        } => read(&tower_file).and_then(|tower| {
            let (main, blade) = (read(&main_file)?, read(&blade_file)?);
            spinmodes::import::elastodyn_tower::import(
                spinmodes::import::elastodyn_tower::TowerFiles {
                    tower_file: &tower,
                    main_file: &main,
                    blade_file: &blade,
                },
            )
            .map_err(|e| format!("spinmodes: {e}"))
        }),
        ImportCommand::Bmodes {
            main_file,
            section_properties_file,
        } => read(&main_file).and_then(|main| {
            let sections = read(&section_properties_file)?;
            spinmodes::import::bmodes::import(spinmodes::import::bmodes::BModesFiles {
                main_file: &main,
                section_properties_file: &sections,
            })
            .map_err(|e| format!("spinmodes: {e}"))
        }),
    };
    match result.and_then(|imported| {
        serde_json::to_string_pretty(&imported).map_err(|e| format!("spinmodes: {e}"))
    }) {
        Ok(json) => {
            println!("{json}");
            ExitCode::SUCCESS
        }
        Err(message) => {
            eprintln!("{message}");
            ExitCode::from(1)
        }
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
    let result = parse_json::<StudyRequest>(&body)
        .and_then(|request| frequencies::study(&request, &limits))
        .and_then(|study| {
            let solved = spinmodes_model::study::solve(&study, &ModelCache::new(0))?;
            Ok(FrequencyResponse::new(&study, solved))
        });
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
        .unwrap_or_else(|_| tracing_subscriber::EnvFilter::new("info"));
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
    let threads = if args.workers > 0 {
        args.workers
    } else {
        std::thread::available_parallelism().map_or(1, |n| n.get())
    };
    // The acceptor and the signal handlers run here, the connections on worker threads of
    // their own (`spinmodes::api::serve`, the path the tests drive too).
    let listener = match std::net::TcpListener::bind(args.addr) {
        Ok(l) => l,
        Err(err) => {
            tracing::error!(addr = %args.addr, "cannot bind: {err}");
            return ExitCode::FAILURE;
        }
    };
    let open_files = raise_open_file_limit();
    let state = AppState::with_cors(
        args.cache_bytes,
        args.limits(open_files),
        args.cors_origins.clone(),
    );
    let grace = state.limits.service.shutdown_grace_seconds;
    let addr = listener.local_addr().map_or(args.addr, |a| a);
    tracing::info!(
        addr = %addr,
        threads,
        open_files,
        max_connections = state.limits.service.max_connections,
        "spinmodes listening"
    );
    match serve_blocking(listener, state, threads, shutdown_signal()) {
        Ok(()) => {
            tracing::info!(grace_seconds = grace, "shut down cleanly");
            ExitCode::SUCCESS
        }
        Err(err) => {
            tracing::error!("server error: {err}");
            ExitCode::FAILURE
        }
    }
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

/// The response as a plain-text report (`spinmodes solve`): per method, one line per speed with
/// `γ` and each mode's `ω̄`; for a physical beam also `Ω` (rad/s and rpm) and each mode's `ω`
/// (rad/s) and `f` (Hz).
fn render_text(response: &FrequencyResponse) -> String {
    use std::fmt::Write;
    let p = &response.parameters;
    let mut out = String::new();
    let _ = write!(
        out,
        "spinmodes: {} bending, ν = {:.6}, δ = {}, μ = {}",
        p.bending, p.nu, p.hub_ratio, p.tip_mass_ratio
    );
    if let Some(t) = p.time_scale {
        let _ = write!(out, ", T = {t:.6} s");
    }
    if let Some(n) = p.gradient_index {
        let _ = write!(out, ", N = {n}");
    }
    out.push('\n');
    let physical = p.time_scale.is_some();
    for table in &response.tables {
        let _ = writeln!(
            out,
            "\n{} {} ({} DOFs)",
            table.method,
            serde_json::to_string(&table.discretization).unwrap_or_default(),
            table.dofs
        );
        let modes = table.rows.first().map_or(0, |r| r.frequencies.len());
        let _ = write!(out, "{:>10}", "γ");
        if physical {
            let _ = write!(out, "{:>12}{:>12}", "Ω rad/s", "rpm");
        }
        for m in 1..=modes {
            let _ = write!(out, "{:>14}", format!("ω̄{m}"));
            if physical {
                let _ = write!(
                    out,
                    "{:>14}{:>14}",
                    format!("ω{m} rad/s"),
                    format!("f{m} Hz")
                );
            }
        }
        out.push('\n');
        for row in &table.rows {
            let _ = write!(out, "{:>10.4}", row.speed_ratio);
            if let (Some(w), Some(r)) = (row.angular_speed, row.rpm) {
                let _ = write!(out, "{w:>12.4}{r:>12.3}");
            }
            for (m, (f, l)) in row.frequencies.iter().zip(&row.eigenvalues).enumerate() {
                match f {
                    Some(f) => {
                        let _ = write!(out, "{f:>14.6}");
                    }
                    None => {
                        let _ = write!(out, "{:>14}", format!("unstable λ={l:.3e}"));
                    }
                }
                if physical {
                    let pick = |v: &Option<Vec<Option<f64>>>| v.as_ref().and_then(|v| v[m]);
                    match (pick(&row.frequencies_rad_s), pick(&row.frequencies_hz)) {
                        (Some(w), Some(hz)) => {
                            let _ = write!(out, "{w:>14.6}{hz:>14.6}");
                        }
                        _ => {
                            let _ = write!(out, "{:>14}{:>14}", "-", "-");
                        }
                    }
                }
            }
            out.push('\n');
        }
    }
    out
}
