/// Frame times of the render loop [ms] over a sliding window, for the HUD, the tests and the
/// frame-time benchmark.
const WINDOW = 240;

export class FrameStats {
  private readonly times = new Float64Array(WINDOW);
  private count = 0;
  private last = -1;
  frames = 0;

  tick(timeMs: number): void {
    if (this.last >= 0) {
      this.times[this.count % WINDOW] = timeMs - this.last;
      this.count++;
    }
    this.last = timeMs;
    this.frames++;
  }

  reset(): void {
    this.count = 0;
    this.last = -1;
  }

  /// Mean, median, 95th percentile and maximum of the window [ms]; `frames` in the window,
  /// `total` since the page opened.
  summary(): { frames: number; total: number; meanMs: number; p50Ms: number; p95Ms: number; maxMs: number } {
    const n = Math.min(this.count, WINDOW);
    const sorted = Array.from(this.times.subarray(0, n)).sort((a, b) => a - b);
    const at = (q: number): number => (n ? sorted[Math.min(n - 1, Math.floor(q * n))] : 0);
    const mean = n ? sorted.reduce((s, v) => s + v, 0) / n : 0;
    return { frames: n, total: this.frames, meanMs: mean, p50Ms: at(0.5), p95Ms: at(0.95), maxMs: n ? sorted[n - 1] : 0 };
  }
}
