/// The WebSocket to the server's /ws: joins with a Hello on every (re)connect, pings once a
/// second for the round-trip latency, reconnects with a capped exponential backoff when the
/// server goes away, and hands every decoded frame to `onEvent`. Bad frames are logged and
/// skipped, never thrown. An Error before the Welcome is the server refusing the hello (no
/// session of that name, a wrong token, a closed role, another protocol version): the
/// connection stops there ('refused', no retry: the same hello would be refused again) and
/// hands the reason to `onRefused`.
import { decodeServerFrame, encodeHello, encodePing, ErrorCode, Role, type ServerEvent } from '../protocol/wire';

/** 'open': the socket is up (joined once the Welcome came); 'refused': the server refused the
 * hello, and the connection has stopped. */
export type ConnectionState = 'connecting' | 'open' | 'reconnecting' | 'closed' | 'refused';

/** Why the server refused the hello: its Error's code and reason (or the client's own reason
 * for a Welcome in another protocol version). */
export interface Refusal {
  code: ErrorCode;
  codeName: string;
  reason: string;
}

export interface JoinRequest {
  url: string;
  session: string;
  role: Role;
  token: string;
  name: string;
}

export interface ConnectionListener {
  onEvent(event: ServerEvent): void;
  onState(state: ConnectionState, reason: string): void;
  /// Round trip of the last ping [ms].
  onLatency(rttMs: number): void;
  /** The server refused the hello; the connection has stopped. */
  onRefused(refusal: Refusal): void;
}

const PING_PERIOD_MS = 1000;
const BACKOFF_MIN_MS = 250;
const BACKOFF_MAX_MS = 4000;

export class Connection {
  private socket: WebSocket | null = null;
  private pingTimer: number | undefined;
  private retryTimer: number | undefined;
  private backoffMs = BACKOFF_MIN_MS;
  private nonce = 0n;
  private stopped = false;
  private welcomed = false;
  /// Frames refused by the decoder since the start (for the HUD and the tests).
  badFrames = 0;
  state: ConnectionState = 'connecting';

  constructor(
    private readonly join: JoinRequest,
    private readonly listener: ConnectionListener,
  ) {}

  start(): void {
    this.stopped = false;
    this.open();
  }

  stop(): void {
    this.stopped = true;
    window.clearInterval(this.pingTimer);
    window.clearTimeout(this.retryTimer);
    this.socket?.close(1000, 'page closed');
    this.setState('closed', 'stopped');
  }

  /** True once the server welcomed this socket's hello (false again on a reconnect). */
  get joined(): boolean {
    return this.welcomed;
  }

  /// Sends one frame if connected; returns false (and the caller keeps its state) otherwise.
  send(frame: Uint8Array): boolean {
    if (!this.socket || this.socket.readyState !== WebSocket.OPEN) return false;
    this.socket.send(frame);
    return true;
  }

  private open(): void {
    let socket: WebSocket;
    try {
      socket = new WebSocket(this.join.url);
    } catch (err) {
      this.scheduleReconnect(`cannot open ${this.join.url}: ${(err as Error).message}`);
      return;
    }
    socket.binaryType = 'arraybuffer';
    this.socket = socket;
    this.welcomed = false;
    socket.onopen = () => {
      this.backoffMs = BACKOFF_MIN_MS;
      socket.send(encodeHello(this.join.session, this.join.role, this.join.token, this.join.name));
      this.setState('open', 'connected');
      window.clearInterval(this.pingTimer);
      this.pingTimer = window.setInterval(() => this.ping(), PING_PERIOD_MS);
      this.ping();
    };
    socket.onmessage = (message: MessageEvent) => {
      if (!(message.data instanceof ArrayBuffer)) {
        this.badFrames++;
        console.warn('flockxr: skipped a text frame; the protocol is binary');
        return;
      }
      const decoded = decodeServerFrame(new Uint8Array(message.data));
      if (!decoded.ok) {
        this.badFrames++;
        console.warn(`flockxr: skipped a bad frame: ${decoded.reason}`);
        // The server's Welcome in a protocol version this page does not speak: nothing it sends will decode.
        if (!this.welcomed && decoded.reason.startsWith('protocol version'))
          this.refuse({ code: ErrorCode.VersionMismatch, codeName: 'VersionMismatch', reason: `the server's ${decoded.reason}: reload the page` });
        return;
      }
      if (decoded.event.kind === 'welcome') this.welcomed = true;
      // An error before the welcome answers the hello (the page sends nothing else that the
      // server refuses before it joined); a shutdown notice is not a refusal.
      if (decoded.event.kind === 'error' && !this.welcomed && decoded.event.code !== ErrorCode.ServerShutdown) {
        this.listener.onEvent(decoded.event);
        this.refuse({ code: decoded.event.code, codeName: decoded.event.codeName, reason: decoded.event.reason });
        return;
      }
      if (decoded.event.kind === 'pong') {
        this.listener.onLatency(performance.now() - decoded.event.clientTimeS * 1000);
        return;
      }
      this.listener.onEvent(decoded.event);
    };
    socket.onclose = (event: CloseEvent) => {
      window.clearInterval(this.pingTimer);
      if (this.socket !== socket) return;
      this.socket = null;
      const reason = event.reason || `connection closed (code ${event.code})`;
      if (this.stopped) this.setState('closed', reason);
      else this.scheduleReconnect(reason);
    };
  }

  private refuse(refusal: Refusal): void {
    this.stopped = true;
    window.clearInterval(this.pingTimer);
    window.clearTimeout(this.retryTimer);
    const socket = this.socket;
    this.socket = null;
    socket?.close(1000, 'hello refused');
    this.setState('refused', `${refusal.codeName}: ${refusal.reason}`);
    this.listener.onRefused(refusal);
  }

  private ping(): void {
    this.nonce += 1n;
    this.send(encodePing(this.nonce, performance.now() / 1000));
  }

  private scheduleReconnect(reason: string): void {
    this.setState('reconnecting', reason);
    window.clearTimeout(this.retryTimer);
    this.retryTimer = window.setTimeout(() => this.open(), this.backoffMs);
    this.backoffMs = Math.min(this.backoffMs * 2, BACKOFF_MAX_MS);
  }

  private setState(state: ConnectionState, reason: string): void {
    this.state = state;
    this.listener.onState(state, reason);
  }
}
