# flockxr-server and flockxr-dronesim on Debian 12. Build from the repository's root:
#   docker build -f deploy/Dockerfile -t flockxr .
# The build stage runs the README's own scripts (install-deps.sh, build.sh); the runtime
# stage holds the two programs, their shared libraries and deploy/ at /etc/flockxr.

FROM debian:12 AS build
WORKDIR /src
COPY scripts/install-deps.sh scripts/install-deps.sh
RUN ./scripts/install-deps.sh && rm -rf /var/lib/apt/lists/*
COPY . .
ENV FLOCKXR_CMAKE_ARGS="-DFLOCKXR_BUILD_TESTS=OFF -DFLOCKXR_BUILD_BENCH=OFF -DFLOCKXR_BUILD_BROWSER_TESTS=OFF"
RUN rm -rf build && ./scripts/build.sh --target flockxr-server flockxr-dronesim

FROM debian:12-slim AS runtime
RUN apt-get update -qq \
 && apt-get install -y -qq --no-install-recommends \
      libcaf-core0.17 libddsc0debian liboctomap1.9 libyaml-cpp0.7 libflatbuffers2 libssl3 \
      curl ca-certificates \
 && rm -rf /var/lib/apt/lists/* \
 && useradd --system --no-create-home --shell /usr/sbin/nologin flockxr
COPY --from=build /src/build/server/flockxr-server /src/build/clients/dronesim/flockxr-dronesim /usr/local/bin/
COPY deploy/ /etc/flockxr/
USER flockxr
EXPOSE 8443
ENTRYPOINT ["/etc/flockxr/entrypoint.sh"]
CMD ["server"]
HEALTHCHECK --interval=10s --timeout=5s --start-period=5s --retries=3 CMD ["/etc/flockxr/entrypoint.sh", "healthcheck"]
