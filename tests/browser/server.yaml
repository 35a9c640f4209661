# The browser tests' server: the defaults (deploy/server.yaml) but for the lease. An emulated
# headset renders in software (SwiftShader): on a loaded 2-core machine one XR frame took up to
# 1.97 s, and the page's keep-alives wait for its main thread, so the product's 2 s lease went
# stale mid-test. These tests are about the page, not lease timing, which tests/session and
# tests/net check at the product's 2 s.
lease:
  stale_after_s: 10.0

sessions:
  - name: paper
    scenario: ../../deploy/scenarios/paper.yaml
