/**
 * The page's prominent "cannot join" panel: what is wrong with the URL's parameters, or why the
 * server refused the hello, each with what would be valid and links that fix it (the server's
 * sessions, the roles, the page without the refused parameter). Shown in the middle of the page
 * over the empty scene; nothing joins while it shows.
 */
import { el } from './dom';

/** One line of the panel. */
export interface ProblemItem {
  /** What is wrong. */
  text: string;
  /** What would be valid (empty: nothing to add). */
  valid: string;
  /** Links that fix it: a label and the page's URL with the fix. */
  links: { label: string; href: string }[];
}

export class ProblemPanel {
  private readonly panel = el('problems');
  private readonly title = el('problems-title');
  private readonly list = el<HTMLUListElement>('problems-list');
  /** The lines shown ("what is wrong. Valid: …"), for the tests; empty while hidden. */
  readonly shown: string[] = [];

  /** Shows the panel with a title and its lines (replacing what it showed). */
  show(title: string, items: ProblemItem[]): void {
    this.title.textContent = title;
    this.shown.length = 0;
    this.list.replaceChildren(
      ...items.map((item) => {
        const li = document.createElement('li');
        const what = document.createElement('div');
        what.className = 'what';
        what.textContent = item.text;
        li.append(what);
        if (item.valid) {
          const valid = document.createElement('div');
          valid.className = 'valid';
          valid.textContent = `Valid: ${item.valid}`;
          li.append(valid);
        }
        if (item.links.length > 0) {
          const links = document.createElement('div');
          links.className = 'links';
          for (const link of item.links) links.append(Object.assign(document.createElement('a'), { href: link.href, textContent: link.label }));
          li.append(links);
        }
        this.shown.push(item.valid ? `${item.text}. Valid: ${item.valid}` : item.text);
        return li;
      }),
    );
    this.panel.hidden = false;
    document.body.dataset.problem = 'shown';
  }

  get visible(): boolean {
    return !this.panel.hidden;
  }
}
