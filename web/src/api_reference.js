// The API reference page (web/api.html): the daemon's own contract, GET /v1/openapi.json (no key
// needed), drawn as one section per tag with each operation's method, path, summary, parameters
// and answers. It reads the document the daemon serves, so it can never describe another build.
const $ = (selector) => document.querySelector(selector);

function element(tag, text, className) {
  const node = document.createElement(tag);
  if (text !== undefined) node.textContent = text;
  if (className) node.className = className;
  return node;
}

// A "$ref" to components resolved (one level: the document's parameters and responses).
function resolved(document, item) {
  if (!item || !item.$ref) return item;
  return item.$ref.replace(/^#\//, "").split("/").reduce((node, key) => node?.[key], document);
}

function parameterRow(parameter) {
  const row = element("tr");
  row.append(element("td", parameter.name), element("td", parameter.in),
    element("td", (parameter.description ?? "").trim()));
  return row;
}

function operationView(document, method, path, operation, shared) {
  const view = element("article", undefined, "operation");
  view.dataset.method = method.toUpperCase();
  view.dataset.path = path;
  const title = element("h3");
  title.append(element("span", method.toUpperCase(), "method"), " ", element("code", path));
  view.append(title, element("p", operation.summary ?? ""));
  if (operation.description) view.append(element("p", operation.description.trim(), "hint"));
  const parameters = [...(shared ?? []), ...(operation.parameters ?? [])].map((p) => resolved(document, p));
  if (parameters.length) {
    const table = element("table");
    table.append(...parameters.map(parameterRow));
    view.append(table);
  }
  const statuses = Object.keys(operation.responses ?? {});
  view.append(element("p", `answers: ${statuses.join(", ")}`, "statuses"));
  return view;
}

function drawReference(document) {
  const byTag = new Map();
  for (const [path, item] of Object.entries(document.paths ?? {}))
    for (const [method, operation] of Object.entries(item)) {
      if (method === "parameters") continue;
      const tag = operation.tags?.[0] ?? "other";
      if (!byTag.has(tag)) byTag.set(tag, []);
      byTag.get(tag).push(operationView(document, method, path, operation, item.parameters));
    }
  const root = $("#api-reference");
  root.replaceChildren();
  for (const [tag, views] of byTag) {
    const section = element("section");
    section.append(element("h2", tag), ...views);
    root.append(section);
  }
  $("#api-status").textContent = `${document.info?.title ?? "reebdex"} ${document.info?.version ?? ""}`;
}

async function load() {
  try {
    const response = await fetch("/v1/openapi.json");
    if (!response.ok) throw new Error(`GET /v1/openapi.json answered ${response.status}`);
    drawReference(await response.json());
  } catch (error) {
    $("#api-status").textContent = error.message;
    $("#api-status").className = "error";
  }
}

load();
