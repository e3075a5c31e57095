# reebdex on Debian bookworm: built with the project's own setup script, run as a non-root user,
# the index on a volume. Build from the repository root:
#   docker build -f docker/Dockerfile -t reebdex .
# Behind a proxy that inspects TLS with its own CA (npm then fails with SELF_SIGNED_CERT_IN_CHAIN),
# hand the host's CA bundle to the build as a secret: mounted for the npm step only, in no layer.
#   docker build --secret id=ca,src=/etc/ssl/certs/ca-certificates.crt -f docker/Dockerfile -t reebdex .
# Without a Docker engine, scripts/test-image builds it with podman and checks it.
FROM debian:bookworm AS build
WORKDIR /src
# The packages in a layer of their own, before the sources: a source change does not reinstall them.
COPY scripts/setup scripts/setup
RUN bash scripts/setup --build-only && rm -rf /var/lib/apt/lists/*
COPY . .
RUN cmake -G Ninja -S . -B build -DCMAKE_BUILD_TYPE=Release -DREEBDEX_BUILD_TESTS=OFF \
    && cmake --build build
RUN --mount=type=secret,id=ca,required=false \
    if [ -f /run/secrets/ca ]; then export NODE_EXTRA_CA_CERTS=/run/secrets/ca; fi \
    && bash scripts/build-web
# The packages owning every library the binaries link, for the runtime stage to install: the
# daemon's, and the asset formats' reader's (Assimp, lib3mf, libseccomp), which it runs.
RUN bash docker/runtime-packages build/reebdex > build/daemon-packages \
    && bash docker/runtime-packages build/reebdex-reader > build/reader-packages \
    && sort -u build/daemon-packages build/reader-packages > build/runtime-packages \
    && cat build/runtime-packages

FROM debian:bookworm
COPY --from=build /src/build/runtime-packages /usr/local/share/reebdex/runtime-packages
RUN apt-get update -qq \
    && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
       $(cat /usr/local/share/reebdex/runtime-packages) curl ca-certificates \
    && rm -rf /var/lib/apt/lists/* \
    && useradd --system --create-home --home-dir /var/lib/reebdex reebdex
COPY --from=build /src/build/reebdex /usr/local/bin/reebdex
# Beside the daemon, where it looks for it (core/reading/reader_location.h).
COPY --from=build /src/build/reebdex-reader /usr/local/bin/reebdex-reader
COPY --from=build /src/build/web /usr/local/share/reebdex/web
# Fails the build if a library is still missing.
RUN ! ldd /usr/local/bin/reebdex /usr/local/bin/reebdex-reader | grep "not found"
USER reebdex
VOLUME /var/lib/reebdex
EXPOSE 8080
# Keys come from the environment (REEBDEX_ADMIN_KEY, REEBDEX_SEARCH_KEY): with keys set the
# daemon may listen on every interface.
HEALTHCHECK --interval=30s --timeout=3s --start-period=10s \
  CMD curl -fsS http://127.0.0.1:8080/health || exit 1
CMD ["reebdex", "serve", "--db", "/var/lib/reebdex/index.db", "--listen", "0.0.0.0:8080", \
     "--web-root", "/usr/local/share/reebdex/web"]
