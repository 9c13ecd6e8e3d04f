# dragfleet service image. Build: docker build -t dragfleet .
FROM rust:1.95-slim-bookworm AS build
WORKDIR /src
COPY . .
RUN cargo build --release --locked -p dragfleet

FROM debian:bookworm-slim
RUN apt-get update \
    && apt-get install -y --no-install-recommends ca-certificates curl \
    && rm -rf /var/lib/apt/lists/* \
    && useradd --system --home /var/lib/dragfleet --create-home dragfleet
COPY --from=build /src/target/release/dragfleet /usr/local/bin/dragfleet
USER dragfleet
WORKDIR /var/lib/dragfleet
ENV DRAGFLEET_BIND=0.0.0.0:8080
EXPOSE 8080
HEALTHCHECK --interval=10s --timeout=3s --retries=3 CMD curl -fsS http://127.0.0.1:8080/readyz || exit 1
ENTRYPOINT ["dragfleet"]
CMD ["serve"]
