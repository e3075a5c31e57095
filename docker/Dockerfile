# reebdex on Debian bookworm: built with the project's own setup script, run as a non-root user,
# the index on a volume. Build from the repository root:
#   docker build -f docker/Dockerfile -t reebdex .
FROM debian:bookworm AS build
COPY . /src
WORKDIR /src
RUN bash scripts/setup && cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DREEBDEX_BUILD_TESTS=OFF \
    && cmake --build build -j "$(nproc)" && bash scripts/build-web

FROM debian:bookworm
RUN apt-get update -qq \
    && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
       libsqlite3-0 zlib1g curl ca-certificates \
    && rm -rf /var/lib/apt/lists/* \
    && useradd --system --create-home --home-dir /var/lib/reebdex reebdex
COPY --from=build /src/build/reebdex /usr/local/bin/reebdex
COPY --from=build /src/build/web /usr/local/share/reebdex/web
USER reebdex
VOLUME /var/lib/reebdex
EXPOSE 8080
# Keys come from the environment (REEBDEX_ADMIN_KEY, REEBDEX_SEARCH_KEY): with keys set the
# daemon may listen on every interface.
HEALTHCHECK --interval=30s --timeout=3s --start-period=10s \
  CMD curl -fsS http://127.0.0.1:8080/health || exit 1
CMD ["reebdex", "serve", "--db", "/var/lib/reebdex/index.db", "--listen", "0.0.0.0:8080", \
     "--web-root", "/usr/local/share/reebdex/web"]
