/** Small DOM builders, so panels read as structure rather than as createElement calls. */
export function el<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  attrs: Record<string, string> = {},
  children: (Node | string)[] = [],
): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === "class") e.className = v;
    else if (k === "text") e.textContent = v;
    else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c);
  return e;
}

export function button(label: string, onClick: () => void, attrs: Record<string, string> = {}): HTMLButtonElement {
  const b = el("button", { type: "button", ...attrs }, [label]);
  b.addEventListener("click", onClick);
  return b;
}

/**
 * A button showing a short label (`short`) whose accessible name is the full one (`name`), so the
 * header fits one row at a 1440 px window while screen readers and tests see "Perspective",
 * "Onion skins"; give it a `title` that says what it does.
 */
export function compactButton(short: string, name: string, onClick: () => void, attrs: Record<string, string> = {}): HTMLButtonElement {
  return button(short, onClick, { "aria-label": name, ...attrs });
}

/** Formats a number for a field without churning the DOM on rounding noise. */
export function fixed(value: number, digits: number): string {
  const s = value.toFixed(digits);
  return s === `-${(0).toFixed(digits)}` ? (0).toFixed(digits) : s;
}

/**
 * Sets an attribute only when it changes: panels sync every frame of a drag, and re-writing an
 * unchanged attribute still costs a style invalidation.
 */
export function setAttr(e: Element, name: string, value: string): void {
  if (e.getAttribute(name) !== value) e.setAttribute(name, value);
}

/** Sets an element's text only when it changes (a new text node means layout). */
export function setText(e: Node, value: string): void {
  if (e.textContent !== value) e.textContent = value;
}
