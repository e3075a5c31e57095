// The settings a new collection may be given on the page (README "Collection settings"; the
// others keep the daemon's defaults). `shown` is the documented default, used only as the
// field's placeholder: an empty field is not sent, so the daemon's own default applies (its
// flags may differ from the documented ones).
export const MAIN_SETTINGS = [
  { name: "persistence", kind: "number", shown: 0.07, step: 0.01, hint: "Reeb graph branches below this fraction of max f are cancelled" },
  { name: "feature_radius", kind: "number", shown: 0.1, step: 0.01, hint: "feature point neighbourhood, fraction of the geodesic diameter" },
  { name: "ranking", kind: "choice", shown: "auto", choices: ["auto", "fused", "rcu", "spectral", "rigid"], hint: "what ranks: the charts, the spectrum, the rigid shape (panoramic views), the three fused with rigid_weight, or fused with a rigid weight chosen for the collection (auto)" },
  { name: "spectral_weight", kind: "number", shown: 0.95, step: 0.05, hint: "w of the fused distance rcu^(1−w) · spectral^w" },
  { name: "rigid_weight", kind: "number", shown: 0, step: 0.05, hint: "r of the fused distance intrinsic^(1−r) · rigid^r under ranking fused (auto chooses it)" },
  { name: "eigenvalues", kind: "integer", shown: 20, step: 1, hint: "Laplace–Beltrami eigenvalues kept (0: none)" },
  { name: "chart_metric", kind: "choice", shown: "log", choices: ["log", "l1", "attributes"], hint: "the distance between two charts" },
  { name: "repair", kind: "choice", shown: "auto", choices: ["auto", "strict", "wrap"], hint: "what to do with meshes cleaning cannot mend" },
  { name: "simplify_above", kind: "integer", shown: 100000, step: 1000, hint: "larger meshes are simplified to this many vertices" },
  { name: "max_vertices", kind: "integer", shown: 2000000, step: 1000, hint: "larger meshes are refused" },
];

// The settings object of a form's filled fields, in the types the API takes.
export function chosenSettings(form) {
  const settings = {};
  for (const setting of MAIN_SETTINGS) {
    const value = form.elements[setting.name].value.trim();
    if (value === "") continue;
    settings[setting.name] = setting.kind === "choice" ? value : Number(value);
  }
  return settings;
}

// One labelled field per setting, empty (the default) to begin with.
export function settingFields() {
  return MAIN_SETTINGS.map((setting) => {
    const label = document.createElement("label");
    label.className = "setting";
    label.title = setting.hint;
    label.append(`${setting.name} `);
    label.append(setting.kind === "choice" ? choiceField(setting) : numberField(setting));
    return label;
  });
}

function numberField(setting) {
  const input = document.createElement("input");
  Object.assign(input, { type: "number", name: setting.name, step: setting.step, placeholder: `${setting.shown} (default)` });
  return input;
}

function choiceField(setting) {
  const select = document.createElement("select");
  select.name = setting.name;
  select.append(new Option(`default (${setting.shown})`, ""), ...setting.choices.map((c) => new Option(c, c)));
  return select;
}
