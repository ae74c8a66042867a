# Multi-stage build: compile with the Rust toolchain, run on a slim Debian as a non-root user.
FROM rust:1.95-slim-bookworm AS build
WORKDIR /src
COPY Cargo.toml Cargo.lock openapi.yaml ./
COPY src ./src
# The model crate (a workspace member; its manifest names its bench, so the whole folder).
COPY crates ./crates
RUN cargo build --release --locked --bin spinmodes

FROM debian:bookworm-slim
RUN useradd --system --uid 10001 --no-create-home spinmodes
COPY --from=build /src/target/release/spinmodes /usr/local/bin/spinmodes
USER spinmodes
# Inside a container the service must listen on every interface.
ENV SPINMODES_ADDR=0.0.0.0:8080 \
    SPINMODES_LOG_FORMAT=json
EXPOSE 8080
ENTRYPOINT ["/usr/local/bin/spinmodes"]
CMD ["serve"]
