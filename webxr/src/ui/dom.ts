/** The page's element with `id`; throws when index.html lacks it (a build mismatch, not input). */
export const el = <T extends HTMLElement>(id: string): T => {
  const found = document.getElementById(id);
  if (!found) throw new Error(`the page lacks #${id}`);
  return found as T;
};
