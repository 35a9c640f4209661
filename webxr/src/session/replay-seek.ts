/**
 * What a replay's answer to a seek left out. The server answers a Seek with the state at that
 * moment (the map, goal, control status, members, plan and team state, each the last one at or
 * before it) and then a ReplayStatus at the sought position. A kind the recording has no message
 * of before that moment is simply not sent, so a seek back to before the first plan (or the
 * first team state) would leave the later one on screen; this tells the page which kinds to
 * clear. Knows nothing of the scene: main.ts clears.
 */
import type { ServerEvent } from '../protocol/wire';

/** The kinds of state a seek's answer carries. */
export const SEEK_STATE_KINDS = ['snapshot', 'goal', 'control', 'members', 'plan', 'team'] as const;
export type SeekStateKind = (typeof SEEK_STATE_KINDS)[number];

/** A status this near the sought position [s] is the seek's (the server reports it exactly). */
const MATCH_S = 0.01;

const isStateKind = (kind: ServerEvent['kind']): kind is SeekStateKind => (SEEK_STATE_KINDS as readonly string[]).includes(kind);

export class SeekReplies {
  private pendingS: number | null = null;
  private readonly seen = new Set<SeekStateKind>();

  /** A Seek to `positionS` [s] went out. */
  sent(positionS: number): void {
    this.pendingS = positionS;
    this.seen.clear();
  }

  /** A frame from the server (any kind; only the state kinds count). */
  frame(kind: ServerEvent['kind']): void {
    if (isStateKind(kind)) this.seen.add(kind);
  }

  /** A ReplayStatus at `positionS` [s]: when it answers the last seek, the state kinds its
   * answer lacked (the scene must show none of them); otherwise none. Each status closes the
   * frames before it, so a reply of an earlier seek never counts for a later one. */
  status(positionS: number): SeekStateKind[] {
    let missing: SeekStateKind[] = [];
    if (this.pendingS !== null && Math.abs(positionS - this.pendingS) <= MATCH_S) {
      missing = SEEK_STATE_KINDS.filter((k) => !this.seen.has(k));
      this.pendingS = null;
    }
    this.seen.clear();
    return missing;
  }
}
