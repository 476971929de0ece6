/**
 * The menu bar: "File" and "Examples" menus that features fill with `menu(name).add(...)`.
 * Menus are native <details> disclosure widgets: keyboard-accessible with no extra code.
 */
import { button, el } from "./dom.ts";

export class Menu {
  readonly element: HTMLDetailsElement;
  private readonly list: HTMLElement;
  private readonly placeholder: HTMLElement;

  constructor(readonly name: string) {
    this.list = el("div", { class: "menu-items", role: "menu", "aria-label": name });
    this.placeholder = el("span", { class: "menu-empty", text: "(nothing yet)" });
    this.list.append(this.placeholder);
    this.element = el("details", { class: "menu" }, [el("summary", { text: name }), this.list]);
  }

  /** Adds an item; returns it so a feature can disable or remove it later. */
  add(label: string, action: () => void, attrs: Record<string, string> = {}): HTMLButtonElement {
    this.placeholder.remove();
    const b = button(label, () => {
      this.element.open = false;
      action();
    }, { role: "menuitem", ...attrs });
    this.list.append(b);
    return b;
  }

  /** Adds a link item (e.g. an example page). */
  addLink(label: string, href: string): HTMLAnchorElement {
    this.placeholder.remove();
    const a = el("a", { href, role: "menuitem", text: label });
    this.list.append(a);
    return a;
  }
}

export class MenuBar {
  readonly element: HTMLElement;
  private readonly menus = new Map<string, Menu>();

  constructor(names: readonly string[]) {
    this.element = el("nav", { class: "menu-bar", "aria-label": "Menu" });
    for (const n of names) this.menu(n);
  }

  /** The menu called `name`, created at the end of the bar if new. */
  menu(name: string): Menu {
    let m = this.menus.get(name);
    if (!m) {
      m = new Menu(name);
      this.menus.set(name, m);
      this.element.append(m.element);
    }
    return m;
  }
}
