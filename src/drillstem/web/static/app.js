// drillstem page: plain fetch against the JSON API under /api/ (no build step).
"use strict";

const state = { mapping: null, format: "yaml", example: null, kinds: [], timer: null, seq: 0 };
const ANALYSES = [
  ["assess", "Assessment"], ["statics", "Statics"], ["modal", "Modal"], ["campbell", "Campbell"],
  ["critical-speeds", "Critical speeds"], ["hydraulics", "Hydraulics"], ["window", "Window"],
  ["simulate", "Simulate"], ["report", "HTML report"],
];
const $ = (id) => document.getElementById(id);

function el(tag, attrs, ...children) {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (k === "class") node.className = v; else if (k.startsWith("on")) node.addEventListener(k.slice(2), v);
    else node.setAttribute(k, v);
  }
  for (const c of children) node.append(c instanceof Node ? c : document.createTextNode(String(c)));
  return node;
}

async function api(path, options) {
  const response = await fetch(path, options);
  let body = null;
  try { body = await response.json(); } catch (e) { body = null; }
  if (!response.ok) {
    const detail = body && body.detail ? body.detail : response.statusText;
    const error = new Error(typeof detail === "string" ? detail : JSON.stringify(detail));
    error.body = body; error.status = response.status;
    throw error;
  }
  return body;
}

// ---- case: text, validation, component table ----------------------------------------------
function setText(text, format) {
  $("case-text").value = text;
  state.format = format || "yaml";
  $("format").textContent = state.format;
  validateSoon(0);
}

function validateSoon(delay) {
  clearTimeout(state.timer);
  state.timer = setTimeout(validate, delay === undefined ? 300 : delay);
}

async function validate() {
  const seq = ++state.seq;
  const params = new URLSearchParams({ format: state.format });
  if (state.example) params.set("example", state.example);
  let answer;
  try {
    answer = await api("/api/cases/validate?" + params, {
      method: "POST", headers: { "content-type": "text/plain" }, body: $("case-text").value,
    });
  } catch (e) {
    answer = { valid: false, errors: [{ field: null, message: e.message }] };
  }
  if (seq !== state.seq) return; // a newer check is on its way
  if (answer.case) state.mapping = answer.case;
  renderTable(answer.errors || []);
  renderMessages(answer);
}

function renderMessages(answer) {
  const status = $("case-status");
  const list = $("messages");
  list.replaceChildren();
  if (answer.valid) {
    status.className = "status valid";
    status.textContent = `valid: ${answer.name}, ${answer.string.length} components, ` +
      `${answer.total_length_m.toFixed(1)} m`;
    return;
  }
  status.className = "status invalid";
  status.textContent = `${answer.errors.length} problem(s) in the case`;
  for (const e of answer.errors) {
    const item = el("li", { "data-field": e.field || "" });
    item.append(e.field ? el("code", {}, e.field) : "", e.field ? " " : "", e.message.replace(e.field + ": ", ""));
    list.append(item);
  }
}

const COLUMNS = ["kind", "od", "id", "length"];

function renderTable(errors) {
  const body = document.querySelector("#components tbody");
  body.replaceChildren();
  const rows = state.mapping && Array.isArray(state.mapping.string) ? state.mapping.string : [];
  rows.forEach((row, i) => {
    const tr = el("tr", {}, el("td", {}, i));
    for (const key of COLUMNS) {
      const field = `string[${i}].${key}`;
      const problem = errors.find((e) => e.field === field);
      let input;
      if (key === "kind") {
        input = el("select", { "data-field": field });
        for (const k of state.kinds) input.append(el("option", { value: k }, k.replaceAll("_", " ")));
        input.value = row.kind;
      } else {
        input = el("input", { "data-field": field, value: row[key] === undefined ? "" : row[key] });
      }
      input.addEventListener("change", () => editCell(i, key, input.value));
      if (problem) input.classList.add("bad");
      const cell = el("td", {}, input);
      if (problem) cell.append(el("span", { class: "field-error" }, problem.message.replace(field + ": ", "")));
      tr.append(cell);
    }
    tr.append(el("td", {}, el("button", { type: "button", title: "remove", onclick: () => removeRow(i) }, "×")));
    body.append(tr);
  });
}

function cellValue(text) {
  const trimmed = text.trim();
  return trimmed !== "" && !Number.isNaN(Number(trimmed)) ? Number(trimmed) : trimmed;
}

async function writeMapping() {
  const answer = await api("/api/cases/yaml", {
    method: "POST", headers: { "content-type": "application/json" }, body: JSON.stringify(state.mapping),
  });
  setText(answer.content, "yaml");
}

function editCell(i, key, text) {
  if (!state.mapping) return;
  state.mapping.string[i][key] = key === "kind" ? text : cellValue(text);
  writeMapping();
}

function removeRow(i) {
  state.mapping.string.splice(i, 1);
  writeMapping();
}

function addRow() {
  if (!state.mapping) state.mapping = { name: "new case", string: [] };
  if (!Array.isArray(state.mapping.string)) state.mapping.string = [];
  state.mapping.string.push({ kind: "drill_collar", od: "6.75 in", id: "2.8125 in", length: "30 ft" });
  writeMapping();
}

function newCase() {
  state.example = null;
  state.mapping = {
    name: "new case",
    string: [
      { kind: "drill_pipe", od: "5 in", id: "4.276 in", length: 1000 },
      { kind: "drill_collar", od: "6.75 in", id: "2.8125 in", length: 120 },
    ],
    stabilizers: [{ distance_from_bit: 20 }],
    wellbore: { diameter: "8.5 in" },
    fluid: { density: 1200 },
    operation: { wob: "20 kN", rpm: 120 },
  };
  writeMapping();
}

async function openExample() {
  const name = $("example-select").value;
  if (!name) return;
  const example = await api("/api/examples/" + encodeURIComponent(name));
  state.example = example.name;
  setText(example.content, example.format);
}

function upload(event) {
  const file = event.target.files[0];
  if (!file) return;
  const suffix = file.name.split(".").pop().toLowerCase();
  const format = { yml: "yaml", yaml: "yaml", toml: "toml", json: "json" }[suffix] || "yaml";
  file.text().then((text) => { state.example = null; setText(text, format); });
}

function downloadBlob(name, text, type) {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const link = el("a", { href: url, download: name });
  document.body.append(link); link.click(); link.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

// ---- job options -----------------------------------------------------------------------------
const DEPTH_ANALYSES = ["assess", "critical-speeds"];  // the ones that take depths (as the CLI)
const FOOT = 0.3048;

// {depths: {start, stop, step} in m, include_pipe_modes} for an analysis that takes them, or
// throws the message to show; the depths are typed in the units shown (m or ft)
function jobOptions(analysis) {
  if (!DEPTH_ANALYSES.includes(analysis)) return {};
  const options = {};
  const text = $("depths").value.trim();
  if (text) {
    const parts = text.split(":").map(Number);
    if (parts.length !== 3 || parts.some((v) => !Number.isFinite(v)) || parts[2] <= 0 || parts[1] < parts[0]) {
      throw new Error(`bit depths: ${text} — expected START:STOP:STEP with STEP > 0 and STOP ≥ START`);
    }
    const scale = $("units").value === "field" ? FOOT : 1;
    const [start, stop, step] = parts.map((v) => v * scale);
    options.depths = { start, stop, step };
  }
  if ($("include-pipe-modes").checked) options.include_pipe_modes = true;
  return options;
}

// ---- jobs ------------------------------------------------------------------------------------
async function run(analysis, label) {
  let options;
  try {
    options = jobOptions(analysis);
    $("options-error").textContent = "";
  } catch (e) {
    $("options-error").textContent = e.message;
    return;
  }
  const card = el("div", { class: "job", "data-analysis": analysis });
  const stateText = el("span", { class: "state" }, "submitting");
  const bar = el("progress", { max: "1", value: "0" });
  const cancel = el("button", { type: "button" }, "Cancel");
  const body = el("div", { class: "body" });
  card.append(el("h3", {}, label, stateText), el("div", {}, bar, " ", cancel), body);
  $("jobs").prepend(card);
  const request = {
    analysis, case: $("case-text").value, format: state.format, units: $("units").value, options,
  };
  if (state.example) request.example = state.example;
  let job;
  try {
    job = await api("/api/jobs", {
      method: "POST", headers: { "content-type": "application/json" }, body: JSON.stringify(request),
    });
  } catch (e) {
    stateText.textContent = "refused"; cancel.remove(); bar.remove();
    body.append(el("p", { class: "error" }, e.message));
    return;
  }
  card.dataset.job = job.id;
  cancel.addEventListener("click", () => api("/api/jobs/" + job.id, { method: "DELETE" }));
  let delay = 50;
  while (!["done", "failed", "cancelled"].includes(job.status)) {
    await new Promise((r) => setTimeout(r, delay));
    delay = Math.min(delay * 1.5, 500);
    job = await api("/api/jobs/" + job.id);
    bar.value = job.progress;
    stateText.textContent = `${job.status} ${(100 * job.progress).toFixed(0)} %`;
  }
  cancel.remove();
  stateText.textContent = job.status;
  card.dataset.status = job.status;
  if (job.status !== "done") {
    bar.remove();
    body.append(el("p", { class: "error" }, job.error || job.status));
    return;
  }
  bar.value = 1;
  showResult(job, body);
}

async function showResult(job, body) {
  if (job.warnings.length) {
    body.append(el("ul", { class: "warnings" }, ...job.warnings.map((w) => el("li", {}, w))));
  }
  const links = el("div", { class: "downloads" });
  for (const name of job.files) {
    links.append(el("a", { href: `/api/jobs/${job.id}/files/${name}`, download: "" }, name));
  }
  if (job.result) {
    links.append(el("a", { href: "#", onclick: (e) => { e.preventDefault();
      downloadBlob(`${job.analysis}.json`, JSON.stringify(job.result, null, 2), "application/json"); } },
    "JSON (as --json)"));
    const table = summaryTable(job.result);
    if (table) body.append(table);
  }
  body.append(links);
  if (job.files.includes("figure.json")) {
    const spec = await api(`/api/jobs/${job.id}/figure`);
    const target = el("div", { class: "figure" });
    body.append(target);
    if (window.Plotly) {
      // the options of report/plotly_style.py CONFIG, as the report draws its figures
      Plotly.newPlot(target, spec.data, spec.layout, { responsive: true, displaylogo: false });
    }
  }
}

const MAIN_LISTS = ["items", "modes", "crossings", "rows", "sections", "probes", "unsafe_bands"];

const bandText = (b) => {
  const lo = b.min_critical_rpm, hi = b.max_critical_rpm;
  const where = lo === null ? `${b.frequency_min_hz.toPrecision(3)} Hz`
    : Math.round(lo) === Math.round(hi) ? `${lo.toFixed(0)} rpm` : `${lo.toFixed(0)}–${hi.toFixed(0)} rpm`;
  return `${b.type} ${where}${b.count > 1 ? " ×" + b.count : ""}${b.type === "lateral" ? " (" + b.family.replaceAll("_", " ") + ")" : ""}`;
};

const ROW_VIEWS = {
  // the assessment: one line per verdict, with its reason
  items: (i) => ({ item: i.what, verdict: i.verdict, reason: i.reason }),
  // critical speeds: one line per depth, the unsafe modes named
  rows: (r) => ({ depth_m: r.depth_m, wob_n: r.wob_n, rpm: r.rpm,
    unsafe: (r.bands || []).filter((b) => b.verdict === "avoid" && b.counted).map(bandText).join("; ") || "safe",
    error: r.error }),
};

function summaryTable(result) {
  const key = MAIN_LISTS.find((k) => Array.isArray(result[k]) && result[k].length);
  const view = ROW_VIEWS[key] || ((r) => r);
  const source = key ? result[key].slice(0, 40).map(view) : [Object.fromEntries(
    Object.entries(result).filter(([, v]) => v === null || typeof v !== "object"))];
  if (!source.length || !Object.keys(source[0]).length) return null;
  const plain = (v) => v === null || typeof v !== "object" ||
    (Array.isArray(v) && v.every((x) => x === null || typeof x !== "object"));
  const columns = Object.keys(source[0]).filter((c) => source.every((r) => plain(r[c])));
  const show = (v) => Array.isArray(v) ? v.map(show).join(", ")
    : typeof v === "number" ? (Number.isInteger(v) ? v : v.toPrecision(5)) : v === null ? "—" : v;
  return el("table", {}, el("tr", {}, ...columns.map((c) => el("th", {}, c))),
    ...source.map((r) => el("tr", {}, ...columns.map((c) => el("td", {}, show(r[c]))))));
}

// ---- start ---------------------------------------------------------------------------------
async function start() {
  for (const [name, label] of ANALYSES) {
    $("run-buttons").append(el("button", { type: "button", "data-run": name, onclick: () => run(name, label) }, label));
  }
  $("units").addEventListener("change", () => {
    $("depths-unit").textContent = $("units").value === "field" ? "ft" : "m";
  });
  $("open-example").addEventListener("click", openExample);
  $("upload").addEventListener("change", upload);
  $("new-case").addEventListener("click", newCase);
  $("add-row").addEventListener("click", addRow);
  $("case-text").addEventListener("input", () => validateSoon());
  $("download-case").addEventListener("click", () =>
    downloadBlob(`case.${state.format}`, $("case-text").value, "text/plain"));
  const [examples, kinds] = await Promise.all([api("/api/examples"), api("/api/component-kinds")]);
  state.kinds = kinds;
  for (const e of examples) $("example-select").append(el("option", { value: e.name }, `${e.name} — ${e.case}`));
  document.body.dataset.ready = "yes";
}

start();
