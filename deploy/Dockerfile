# flockxr-server, flockxr-dronesim and the web client on Debian 12. From the repository's root:
#   docker build -f deploy/Dockerfile -t flockxr .
# (classic builder or BuildKit; where builds have no bridge network: --network host).
# The build stage starts from the bare debian:12 and runs the README's own scripts
# (install-deps.sh --no-browser, build.sh), dependencies first, then the sources, so that a
# change to deploy/ or docs/ rebuilds only the runtime stage's last layer. The runtime stage
# holds the programs, their shared libraries, the web client and deploy/ (docs/DEPLOY.md).
#
# Behind a TLS-intercepting proxy, npm in the build needs the proxy's CA certificate(s):
#   --build-arg FLOCKXR_EXTRA_CA_CERTS="$(cat /usr/local/share/ca-certificates/*.crt)"
# (PEM text; used through NODE_EXTRA_CA_CERTS by the dependency step only, removed after it,
# never in the runtime image).

# The sources the build reads, gathered in a stage of their own: the build stage copies them in
# one layer (each layer of a large stage is a full copy under dockerd's vfs driver), and the
# copy is cached while they are unchanged, whatever else in the context changes.
FROM scratch AS sources
COPY CMakeLists.txt /src/
COPY cmake/ /src/cmake/
COPY schema/ /src/schema/
COPY actors/ /src/actors/
COPY server/ /src/server/
COPY clients/ /src/clients/
COPY webxr/ /src/webxr/

FROM debian:12 AS build
WORKDIR /src
ARG FLOCKXR_EXTRA_CA_CERTS=""
COPY scripts/install-deps.sh scripts/build.sh scripts/
COPY webxr/package.json webxr/package-lock.json webxr/
# dpkg without an fsync per file (as Docker's own Debian images do): apt's step takes minutes
# less; the build stage is thrown away.
RUN echo force-unsafe-io > /etc/dpkg/dpkg.cfg.d/flockxr-unsafe-io \
 && if [ -n "$FLOCKXR_EXTRA_CA_CERTS" ]; then \
      printf '%s\n' "$FLOCKXR_EXTRA_CA_CERTS" > /tmp/extra-ca.pem; \
      export NODE_EXTRA_CA_CERTS=/tmp/extra-ca.pem; \
    fi \
 && ./scripts/install-deps.sh --no-browser \
 && rm -rf /var/lib/apt/lists/* /root/.npm /tmp/extra-ca.pem
COPY --from=sources /src/ /src/
RUN FLOCKXR_CMAKE_ARGS="-DFLOCKXR_BUILD_TESTS=OFF -DFLOCKXR_BUILD_BENCH=OFF -DFLOCKXR_BUILD_BROWSER_TESTS=OFF" \
      ./scripts/build.sh --target flockxr-server flockxr-dronesim flockxr-webxr \
 && strip build/server/flockxr-server build/clients/dronesim/flockxr-dronesim

FROM debian:12-slim AS runtime
RUN echo force-unsafe-io > /etc/dpkg/dpkg.cfg.d/flockxr-unsafe-io \
 && apt-get update -qq \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
      libcaf-core0.17 libddsc0debian liboctomap1.9 libyaml-cpp0.7 libflatbuffers2 libssl3 libspdlog1.10 \
      curl >/dev/null \
 && rm -rf /var/lib/apt/lists/* /var/cache/apt/*.bin /etc/dpkg/dpkg.cfg.d/flockxr-unsafe-io \
 && useradd --system --no-create-home --shell /usr/sbin/nologin flockxr
ENV FLOCKXR_WEB_ROOT=/usr/share/flockxr/web
USER flockxr
EXPOSE 8443
ENTRYPOINT ["/etc/flockxr/entrypoint.sh"]
CMD ["server"]
# The server: /healthz answers ok; the fleet (no HTTP): its flockxr-dronesim runs.
HEALTHCHECK --interval=5s --timeout=5s --start-period=5s --retries=3 CMD ["/etc/flockxr/entrypoint.sh", "healthcheck"]
COPY --from=build /src/build/server/flockxr-server /src/build/clients/dronesim/flockxr-dronesim /usr/local/bin/
COPY --from=build /src/build/webxr/dist/ /usr/share/flockxr/web/
COPY deploy/ /etc/flockxr/
