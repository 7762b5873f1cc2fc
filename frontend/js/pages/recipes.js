// Recipes (vehicle models) for engineers: the current version, its history, and an edit that
// PUTs a new version. Viewers see the same page without the edit controls (the API refuses them too).
import { api, POSITIONS } from "../api.js";
import { clear, errorBox, h } from "../dom.js";
import { num, when } from "../format.js";

// [name, label, type]; an optional number left empty is left out of the document (the recipe then has none)
const FIELDS = [["name", "name", "text"], ["body", "body", "text"], ["rim_diameter_mm", "rim Ø mm", "number"],
  ["lip_offset_mm", "lip offset mm", "number"], ["process_tolerance_mm", "ride-height spec ± mm", "number"],
  ["tolerance_mm", "measurement requirement ± mm", "number"], ["rim_diameter_u_mm", "rim Ø u mm (1σ)", "number"],
  ["lip_offset_u_mm", "lip offset u mm (1σ)", "number"], ["left_right_limit_mm", "left − right limit mm (empty: none)", "optional"]];

function editor(recipe, me, saved) {
  const readonly = !me.may_configure;
  const input = (name, type, value) => h("input", { name, type: type === "text" ? "text" : "number", value: value ?? "", readonly,
    step: type === "text" ? null : "any", size: 12 });
  const byPosition = recipe.process_tolerance_by_position_mm || {};
  const message = h("div");
  const form = h("form", { class: "stack", id: "recipe-form", onsubmit: async (ev) => {
    ev.preventDefault();
    const data = new FormData(form);
    const doc = { format: recipe.format, code: recipe.code, nominal_mm: {}, process_tolerance_by_position_mm: {} };
    for (const [name, , type] of FIELDS) {
      const value = data.get(name);
      if (type === "text") doc[name] = value;
      else if (type === "number" || value !== "") doc[name] = Number(value);
    }
    // the arch structure (the lip guard's): kept as it is unless its width changes, which makes a new revision of it
    const cladding = data.get("cladding_mm");
    const structure = recipe.arch_structure;
    if (cladding !== "") {
      doc.arch_structure = structure && Number(cladding) === structure.cladding_mm ? structure
        : { cladding_mm: Number(cladding), version: (structure?.version || 0) + 1, source: `recipe editor, ${me.name}` };
    }
    for (const p of POSITIONS) {
      doc.nominal_mm[p] = Number(data.get(`nominal_${p}`));
      const own = data.get(`process_tolerance_${p}`);
      if (own !== "") doc.process_tolerance_by_position_mm[p] = Number(own);
    }
    try {
      const answer = await api(`/vehicle-models/${encodeURIComponent(recipe.code)}`, { method: "PUT", body: doc });
      saved(answer);
    } catch (err) { clear(message, errorBox(err)); }
  } },
  h("div", { class: "filters" }, FIELDS.map(([name, label, type]) => h("label", {}, label, input(name, type, recipe[name])))),
  h("div", { class: "filters" }, POSITIONS.map((p) => h("label", {}, `nominal ${p} mm`, input(`nominal_${p}`, "number", recipe.nominal_mm[p])))),
  h("div", { class: "filters" }, h("label", {}, "arch cladding band mm (0: none, empty: unknown)",
    input("cladding_mm", "optional", recipe.arch_structure?.cladding_mm)),
  h("span", { class: "note", id: "arch-structure" }, recipe.arch_structure
    ? `structure v${recipe.arch_structure.version}: ${recipe.arch_structure.steps.join(" → ")}${recipe.arch_structure.source ? ` (${recipe.arch_structure.source})` : ""}`
    : "structure unknown: the lip is not held to a band's edges")),
  h("div", { class: "filters" }, POSITIONS.map((p) => h("label", {}, `spec ± ${p} mm (empty: the recipe's)`,
    input(`process_tolerance_${p}`, "optional", byPosition[p])))),
  h("p", { class: "note" }, "a car is judged against the ride-height spec, nominal ± spec, with each height's uncertainty U (ISO 14253-1); " +
    "the measurement requirement is the largest U (and gauge error) allowed, and the tolerance of the gauge studies"),
  readonly ? h("p", { class: "note" }, "read only: your role may not change recipes")
    : h("div", { class: "filters" }, h("button", { class: "primary", type: "submit", id: "save-recipe" }, "Save as new version"),
      h("span", { class: "note" }, "an edit never changes stored results: they keep the version they were measured with")),
  message);
  return form;
}

export async function render(root, { arg, params, me }) {
  const models = await api("/vehicle-models");
  const code = params.code || arg || models.items[0]?.code;
  const detail = h("div", { class: "stack grow" });
  const list = h("table", { id: "recipe-list" }, h("thead", {}, h("tr", {}, ["code", "name", "v", ...POSITIONS, "spec ±", "U req ±"].map((t) => h("th", {}, t)))),
    h("tbody", {}, models.items.map((m) => h("tr", { class: "click", onclick: () => { location.hash = `#/recipes?code=${encodeURIComponent(m.code)}`; } },
      h("td", {}, h("b", {}, m.code)), h("td", {}, m.name), h("td", {}, `v${m.version}`),
      POSITIONS.map((p) => h("td", { class: "r" }, num(m.nominal_mm[p], 1))), h("td", { class: "r" }, num(m.process_tolerance_mm, 2)),
      h("td", { class: "r" }, num(m.tolerance_mm, 2))))));
  clear(root, h("h1", {}, "Recipes"), h("div", { class: "row" }, h("div", { class: "panel" }, list), detail));

  async function show(c) {
    const [recipe, versions] = await Promise.all([api(`/vehicle-models/${encodeURIComponent(c)}`),
      api(`/vehicle-models/${encodeURIComponent(c)}/versions`)]);
    clear(detail,
      h("div", { class: "panel" }, h("h2", {}, `${recipe.code} · ${recipe.name} — version ${recipe.version}`),
        editor(recipe, me, () => render(root, { arg, params: { code: c }, me }))),
      h("div", { class: "panel" }, h("h2", {}, "Versions"), h("table", {}, h("thead", {}, h("tr", {}, ["v", "created", "by", ...POSITIONS, "spec ±", "U req ±", "rim Ø"].map((t) => h("th", {}, t)))),
        h("tbody", {}, versions.items.slice().reverse().map((v) => h("tr", {}, h("td", {}, `v${v.version}${v.retired ? " (retired)" : ""}`),
          h("td", {}, when(v.created_at)), h("td", {}, v.created_by), POSITIONS.map((p) => h("td", { class: "r" }, num(v.nominal_mm[p], 2))),
          h("td", { class: "r" }, num(v.process_tolerance_mm, 2)), h("td", { class: "r" }, num(v.tolerance_mm, 2)),
          h("td", { class: "r" }, num(v.rim_diameter_mm, 1))))))));
  }
  if (code) await show(code).catch((err) => clear(detail, errorBox(err)));
}
