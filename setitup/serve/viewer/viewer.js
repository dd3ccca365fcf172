// The setitup viewer: a layout document (docs/layout-format.md) drawn to scale as SVG, its
// relations as an overlay, objects that can be dragged and pinned, and arrange again.
// Plain ES module, no build step; it talks only to the server that serves it.

const SVG = "http://www.w3.org/2000/svg";
const $ = (id) => document.getElementById(id);

const state = {
  doc: null,        // the layout document shown
  id: null,         // its id on the server
  pinned: new Set(),
  family: null,
  corrected: false, // the request was corrected in the Understood panel
  request: null,    // the corrected request model Arrange sends (while corrected)
};
// For scripts and tests: the document shown, its id, the pins, the correction.
window.setitup = state;

// -- talking to the server ----------------------------------------------------------------

async function call(path, body) {
  const headers = { "Content-Type": "application/json" };
  const token = sessionStorage.getItem("setitup-token");
  if (token) headers.Authorization = `Bearer ${token}`;
  const init = body === undefined ? { headers }
    : { method: "POST", headers, body: JSON.stringify(body) };
  let resp = await fetch(path, init);
  // 503: the workers are still loading their weights (a server just started); wait.
  for (let tries = 0; resp.status === 503 && tries < 120; tries++) {
    say("the server is loading its weights…");
    await new Promise((done) => setTimeout(done, 1000));
    resp = await fetch(path, init);
  }
  const data = await resp.json().catch(() => ({ error: `HTTP ${resp.status}` }));
  if (resp.status === 401) $("token-box").hidden = false;
  if (!resp.ok) throw new Error(data.error || `HTTP ${resp.status}`);
  return data;
}

function say(text, kind) {
  const s = $("status");
  s.textContent = text;
  s.className = kind || "";
}

// -- the request form -----------------------------------------------------------------------

async function loadFamilies() {
  const families = await call("/families");
  const select = $("family");
  select.replaceChildren(...families.map((f) => new Option(f.name, f.name)));
  const planners = await call("/planners");
  $("planner").replaceChildren(...planners.map((p) => new Option(
    p.name + (p.needs_model ? " (needs a model)" : ""), p.name)));
  $("planner").value = "offline";
  const wanted = new URLSearchParams(location.search).get("family");
  if (wanted && families.some((f) => f.name === wanted)) select.value = wanted;
  await chooseFamily(select.value);
}

async function chooseFamily(name) {
  state.family = await call(`/families/${encodeURIComponent(name)}`);
  const req = state.family.default_request;
  if (req) {
    $("instruction").value = req.instruction;
    $("objects").value = req.objects.join("\n");
  }
}

function objectNames() {
  return $("objects").value.split(/[\n,]/).map((s) => s.trim()).filter(Boolean);
}

async function arrange() {
  const body = {
    family: $("family").value,
    instruction: $("instruction").value.trim() || null,
    objects: objectNames(),
    planner: $("planner").value,
    seed: Number($("seed").value) || 0,
  };
  // Corrected in the panel: the edited request model is the whole request, not the prose.
  const corrected = state.corrected && state.request;
  const asked = corrected ? JSON.stringify(state.request) : null;
  if (corrected) {
    delete body.instruction;
    body.request = requestBody(state.request);
  }
  if (state.doc && state.pinned.size) {
    body.fixed = {};
    for (const o of state.doc.objects) if (state.pinned.has(o.name)) body.fixed[o.name] = o.pose;
  }
  say("arranging…");
  $("arrange").disabled = true;
  try {
    const doc = await call("/arrange", body);
    // Still corrected: the correction as sent stands (what the planner made of it shows as
    // held or not); a wish edited in the panel takes the words the server described it in.
    if (corrected && state.corrected && JSON.stringify(state.request) === asked) {
      const planned = doc.request?.wishes || [];
      const wishes = state.request.wishes || [];
      if (planned.length === wishes.length) {
        wishes.forEach((w, i) => { if (!w.text) w.text = planned[i].text; });
      }
    }
    show(doc, doc.id);
  } catch (err) {
    say(`error: ${err.message}`, "error");
  } finally {
    $("arrange").disabled = false;
  }
}

// -- drawing --------------------------------------------------------------------------------

function el(name, attrs = {}, parent = null) {
  const node = document.createElementNS(SVG, name);
  for (const [k, v] of Object.entries(attrs)) node.setAttribute(k, v);
  if (parent) parent.appendChild(node);
  return node;
}

function colour(category) {
  let h = 0;
  for (const c of category) h = (h * 31 + c.charCodeAt(0)) % 360;
  return `hsl(${h}, 55%, 70%)`;
}

function show(doc, id) {
  state.doc = doc;
  state.id = id;
  state.pinned = new Set(doc.objects.filter((o) => o.fixed).map((o) => o.name));
  const svg = $("layout");
  svg.dataset.layoutId = id || "";
  draw();
  describe();
  const blob = new Blob([JSON.stringify(strip(doc), null, 2)], { type: "application/json" });
  const link = $("download");
  link.href = URL.createObjectURL(blob);
  link.hidden = false;
  const rep = doc.report || {};
  say(`${rep.status || "?"}: ${rep.satisfied ?? "?"}/${rep.total ?? "?"} relations hold, ` +
      `${(rep.collisions || []).length} collisions`, rep.status);
}

function strip(doc) {
  const { id, links, ...rest } = doc;
  return rest;
}

function draw() {
  const doc = state.doc;
  const svg = $("layout");
  const L = doc.table.length, D = doc.table.depth, pad = 0.15;
  svg.setAttribute("viewBox", `${-pad} ${-pad} ${L + 2 * pad} ${D + 2 * pad}`);
  svg.replaceChildren();
  el("rect", { class: "table", x: 0, y: 0, width: L, height: D }, svg);
  const seats = (doc.report?.understanding?.seats) || [];
  for (const s of seats) {
    const g = el("g", { class: "seat" }, svg);
    const [fx, fy] = s.forward;
    const cx = s.point[0] - fx * 0.07, cy = D - (s.point[1] - fy * 0.07);
    el("circle", { cx, cy, r: 0.04 }, g);
    el("text", { x: cx, y: cy }, g).textContent = s.label;
  }
  for (const o of doc.objects) {
    const [x, y, theta] = o.pose;
    const g = el("g", {
      class: "object" + (state.pinned.has(o.name) ? " pinned" : ""),
      transform: `translate(${x} ${D - y})`,
    }, svg);
    g.dataset.name = o.name;
    const [w, h] = o.size;
    el("rect", { x: -w / 2, y: -h / 2, width: w, height: h, fill: colour(o.category),
                 transform: `rotate(${(-theta * 180) / Math.PI})` }, g);
    el("text", { x: 0, y: 0 }, g).textContent = o.name;
    g.addEventListener("mouseenter", () => highlightObject(o.name, true));
    g.addEventListener("mouseleave", () => highlightObject(o.name, false));
    g.addEventListener("pointerdown", (ev) => startDrag(ev, o, g));
  }
  // Relations drawn over the objects but letting the pointer through to them (a relation is
  // hovered in the list beside the drawing).
  const overlay = el("g", { id: "overlay" }, svg);
  const byName = Object.fromEntries(doc.objects.map((o) => [o.name, o]));
  (doc.report?.relations || []).forEach((r, i) => {
    const args = r.relation.slice(1).filter((n) => byName[n]);
    const cls = `rel ${r.holds ? "holds" : "fails"}`;
    let shape;
    if (args.length >= 2) {
      const pts = args.map((n) => `${byName[n].pose[0]},${D - byName[n].pose[1]}`).join(" ");
      shape = el("polyline", { class: cls, points: pts }, overlay);
    } else if (args.length === 1) {
      const [x, y] = byName[args[0]].pose;
      shape = el("circle", { class: cls, cx: x, cy: D - y, r: 0.03 }, overlay);
    } else return;
    shape.dataset.index = i;
  });
  listObjects();
  listRelations();
}

function relationText(r) {
  return `${r.relation[0]}(${r.relation.slice(1).join(", ")})`;
}

function listRelations() {
  const ul = $("relations");
  ul.replaceChildren(...(state.doc.report?.relations || []).map((r, i) => {
    const li = document.createElement("li");
    li.className = `relation-item ${r.holds ? "holds" : "fails"}`;
    li.dataset.index = i;
    li.textContent = relationText(r) + (r.margin == null ? "" : `  margin ${r.margin.toFixed(3)}`);
    li.addEventListener("mouseenter", () => highlightRelation(i, true));
    li.addEventListener("mouseleave", () => highlightRelation(i, false));
    return li;
  }));
}

function listObjects() {
  const ul = $("object-list");
  ul.replaceChildren(...state.doc.objects.map((o) => {
    const li = document.createElement("li");
    li.textContent = o.name;
    const pin = document.createElement("button");
    pin.className = "pin";
    pin.dataset.name = o.name;
    pin.textContent = state.pinned.has(o.name) ? "unpin" : "pin";
    pin.addEventListener("click", () => togglePin(o.name));
    li.appendChild(pin);
    return li;
  }));
}

function togglePin(name) {
  if (state.pinned.has(name)) state.pinned.delete(name); else state.pinned.add(name);
  draw();
}

function highlightObject(name, on) {
  const rels = (state.doc.report?.relations || []).map((r, i) => [r, i])
    .filter(([r]) => r.relation.slice(1).includes(name));
  document.querySelectorAll(".object").forEach((g) =>
    g.classList.toggle("highlight", on && g.dataset.name === name));
  for (const [, i] of rels) markRelation(i, on);
  if (on) {
    const o = state.doc.objects.find((x) => x.name === name);
    const lines = rels.map(([r]) => `${r.holds ? "✓" : "✗"} ${relationText(r)}` +
      (r.margin == null ? "" : ` (margin ${r.margin.toFixed(3)})`));
    $("info").textContent = `${name}  x=${o.pose[0].toFixed(3)} y=${o.pose[1].toFixed(3)} ` +
      `θ=${o.pose[2].toFixed(3)}${state.pinned.has(name) ? "  (pinned)" : ""}\n` +
      (lines.join("\n") || "no relation names it");
  }
}

function markRelation(i, on) {
  document.querySelectorAll(`[data-index="${i}"]`).forEach((n) =>
    n.classList.toggle("highlight", on));
}

function highlightRelation(i, on) {
  const r = state.doc.report.relations[i];
  markRelation(i, on);
  const names = r.relation.slice(1);
  document.querySelectorAll(".object").forEach((g) =>
    g.classList.toggle("highlight", on && names.includes(g.dataset.name)));
  if (on) {
    $("info").textContent = `${relationText(r)}: ${r.holds ? "holds" : "fails"}` +
      (r.margin == null ? "" : `, margin ${r.margin.toFixed(3)}`) +
      (r.holds ? "" : `, violation ${r.violation.toFixed(3)}`);
  }
}

// -- dragging and pinning -------------------------------------------------------------------

function tablePoint(ev) {
  const svg = $("layout");
  const p = svg.createSVGPoint();
  p.x = ev.clientX;
  p.y = ev.clientY;
  const q = p.matrixTransform(svg.getScreenCTM().inverse());
  return [q.x, state.doc.table.depth - q.y];
}

function startDrag(ev, obj, g) {
  ev.preventDefault();
  const [sx, sy] = tablePoint(ev);
  const [ox, oy] = obj.pose;
  g.setPointerCapture(ev.pointerId);
  let moved = false;
  const move = (e) => {
    const [x, y] = tablePoint(e);
    const L = state.doc.table.length, D = state.doc.table.depth;
    obj.pose = [Math.min(L, Math.max(0, ox + x - sx)), Math.min(D, Math.max(0, oy + y - sy)),
                obj.pose[2]];
    g.setAttribute("transform", `translate(${obj.pose[0]} ${D - obj.pose[1]})`);
    moved = true;
  };
  const up = async () => {
    g.removeEventListener("pointermove", move);
    g.removeEventListener("pointerup", up);
    if (!moved) return;
    state.pinned.add(obj.name);
    await recheck();
  };
  g.addEventListener("pointermove", move);
  g.addEventListener("pointerup", up);
}

async function recheck() {
  // The relations measured again on the moved layout (the plan stays as it was).
  const doc = state.doc;
  try {
    const got = await call("/check", { table: doc.table, objects: doc.objects,
                                       relations: doc.relations });
    doc.report = { ...doc.report, ...got.report };
    for (const o of doc.objects) o.fixed = state.pinned.has(o.name);
    show(doc, state.id);
  } catch (err) {
    say(`error: ${err.message}`, "error");
  }
}

// -- what the planner understood, and correcting it ------------------------------------------
//
// The Understood panel is built from the request model the planner planned (doc.request). Any
// edit there makes the state *corrected*: state.request holds the edited request model and
// Arrange sends it instead of the prose (POST /arrange with `request`, no `instruction`).
// Editing the prose drops the correction.

const SEATS = ["front", "back", "left", "right"];
const SEATINGS = ["across", "side_by_side", "ends", "head"];
// The region parameters a wish may have changed in the panel: kind -> parameter -> values.
const REGIONS = {
  half: { half: ["left", "right", "front", "back"] },
  corner: { fb: ["back", "front"], lr: ["left", "right"] },
  end: { side: ["left", "right"] },
  edge: { edge: ["front", "back", "left", "right", "near", "far"] },
};

const clone = (x) => (x == null ? x : JSON.parse(JSON.stringify(x)));

function shownRequest() {
  return state.corrected ? state.request : state.doc?.request;
}

// The request being edited: the one shown, copied on the first edit (the state is corrected
// from then on).
function draft() {
  if (!state.corrected) {
    state.request = clone(state.doc.request);
    state.corrected = true;
  }
  return state.request;
}

// The people being edited: the request's, or the ones the family counted where the request
// left them to it.
function draftPeople() {
  const req = draft();
  if (!req.people) {
    req.people = (state.doc.report?.understanding?.persons || []).map((p) => ({
      name: p.name, kind: p.kind || "adult", handedness: p.handedness || "right",
      hands: { ...(p.hands || {}) }, speaker: !!p.speaker, seat: p.seat ?? null,
      beside: p.beside ?? null,
    }));
  }
  return req.people;
}

function edited() {
  describe();
}

function dropCorrection() {
  if (!state.corrected) return;
  state.corrected = false;
  state.request = null;
  if (state.doc) describe();
}

// The request model as sent: without the marks of where each part came from (the server
// sets them).
function requestBody(req) {
  const out = clone(req);
  for (const key of ["people", "wishes", "relations"]) {
    for (const item of out[key] || []) delete item.source;
  }
  return out;
}

function wishText(w) {
  if (w.text) return w.text;
  const said = Object.entries(w.parameters || {}).filter(([k]) => k !== "said")
    .map(([k, v]) => `${k}=${v}`).join(" ");
  const whom = [...(w.targets || []), ...(w.people || [])].join(", ");
  return (w.negated ? "not " : "") + `${(w.objects || []).join(", ")}: ${w.kind}` +
    (whom ? ` ${whom}` : "") + (said ? ` (${said})` : "");
}

function node(tag, props = {}, ...children) {
  const n = Object.assign(document.createElement(tag), props);
  for (const c of children) if (c != null) n.append(c);
  return n;
}

function select(values, value, data, onChange) {
  const s = document.createElement("select");
  for (const v of values) {
    const [val, text] = Array.isArray(v) ? v : [v, v];
    s.append(new Option(text, val));
  }
  if (value != null && !values.some((v) => (Array.isArray(v) ? v[0] : v) === value)) {
    s.append(new Option(value, value));  // a value the panel does not offer: kept as it is
  }
  s.value = value ?? "";
  Object.assign(s.dataset, data);
  s.addEventListener("change", () => onChange(s.value));
  return s;
}

function button(text, data, onClick, id) {
  const b = node("button", { type: "button", textContent: text });
  if (id) b.id = id;
  Object.assign(b.dataset, data);
  b.addEventListener("click", onClick);
  return b;
}

function freshName(people) {
  const names = new Set(people.map((p) => p.name));
  let i = people.length + 1;
  while (names.has(`guest ${i}`)) i++;
  return `guest ${i}`;
}

function removePerson(i) {
  const req = draft();
  const people = draftPeople();
  const [gone] = people.splice(i, 1);
  for (const p of people) if (p.beside === gone.name) p.beside = null;
  // A wish about the person removed has nobody left to be about.
  req.wishes = (req.wishes || []).filter((w) => !(w.people || []).includes(gone.name));
  edited();
}

function peopleRows(req) {
  const people = req.people
    || (state.doc.report?.understanding?.persons || []);
  const rows = people.map((p, i) => {
    const set = (field) => (value) => {
      draftPeople()[i][field] = value === "" ? null : value;
      edited();
    };
    return node("li", { className: "person" },
      node("span", { className: "person-name",
                     textContent: p.name + (p.speaker ? " (speaker)" : "") }), " ",
      select(["adult", "child"], p.kind || "adult",
             { person: String(i), field: "kind" }, set("kind")), " ",
      select(["left", "right"], p.handedness || "right",
             { person: String(i), field: "handedness" }, set("handedness")), " hand, seat ",
      select([["", "—"], ...SEATS], p.seat ?? "", { person: String(i), field: "seat" },
             set("seat")), " ",
      button("remove", { person: String(i), action: "remove" }, () => removePerson(i)));
  });
  rows.forEach((li, i) => { li.dataset.person = String(i); });
  return node("ul", { id: "people" }, ...rows);
}

function seatingRow(req) {
  const values = [["", "—"], ...SEATINGS];
  for (const extra of ["split", "by_kind"]) {
    if (state.doc.request?.seating === extra || req.seating === extra) values.push(extra);
  }
  const s = select(values, req.seating ?? "", { field: "seating" }, (value) => {
    const r = draft();
    r.seating = value || null;
    if (r.seating !== "split") r.split = null;
    else if (!r.split) r.split = clone(state.doc.request?.split) || null;
    edited();
  });
  s.id = "seating-select";
  return node("p", {}, node("label", { htmlFor: "seating-select", className: "inline",
                                       textContent: "seating " }), s);
}

function wishRows(req, checked) {
  const names = (state.doc.objects || []).map((o) => o.name);
  const rows = (req.wishes || []).map((w, i) => {
    const text = wishText(w);
    const got = checked.get(w.text);
    const line = got ? `${got.held ? "held" : "not held"}: “${got.text}” (${got.kind}): ` +
      `${got.measure}` : `“${text}” (${w.kind})` + (w.text ? ": not checked on this layout"
                                                     : ": edited, not arranged yet");
    const li = node("li", { className: "wish" + (got ? (got.held ? " held" : " not-held") : "") },
      node("span", { className: "wish-text", textContent: line }));
    li.dataset.wish = String(i);
    const change = (fn) => (value) => {
      const ww = draft().wishes[i];
      fn(ww, value);
      ww.text = "";  // the words no longer say it: the server describes it anew
      if (ww.parameters) delete ww.parameters.said;
      edited();
    };
    for (const [param, values] of Object.entries(REGIONS[w.kind] || {})) {
      if (!(param in (w.parameters || {}))) continue;
      li.append(" ", param, " ", select(values, w.parameters[param],
        { wish: String(i), field: param }, change((ww, v) => { ww.parameters[param] = v; })));
    }
    if ((w.targets || []).length) {
      li.append(" target ", select(names, w.targets[0], { wish: String(i), field: "target" },
        change((ww, v) => { ww.targets[0] = v; })));
    }
    li.append(" ", button("remove", { wish: String(i), action: "remove" }, () => {
      draft().wishes.splice(i, 1);
      edited();
    }));
    return li;
  });
  return node("ul", { id: "wishes" }, ...rows);
}

function describe() {
  const rep = state.doc.report || {};
  const u = rep.understanding || {};
  const req = shownRequest();
  const box = $("understanding");
  const parts = [];
  const para = (t, cls) => node("p", { textContent: t, className: cls || "" });
  if (state.corrected) {
    parts.push(node("p", { id: "corrected-note", className: "corrected" },
      "corrected: Arrange sends this reading, not the prose ",
      button("use the prose", {}, dropCorrection, "use-prose")));
  }
  if (u.persons?.length) {  // what the layout shown was planned for
    parts.push(para(`${u.persons.length} ${u.persons.length === 1 ? "person" : "people"}: ` +
      u.persons.map((p) => p.name + (p.kind === "child" ? " (child)" : "") +
        (p.handedness === "left" ? " left-handed" : "")).join(", ")));
  }
  if (u.seating) parts.push(para(`seating ${u.seating}`));
  const checked = new Map((rep.wishes || []).map((w) => [w.text, w]));
  if (req) {
    parts.push(node("h4", { textContent: "People" }), peopleRows(req),
      button("add a person", {}, () => {
        const people = draftPeople();
        people.push({ name: freshName(people), kind: "adult", handedness: "right", hands: {},
                      speaker: false, seat: null, beside: null });
        edited();
      }, "add-person"),
      seatingRow(req), node("h4", { textContent: "Wishes" }), wishRows(req, checked));
  }
  // The wishes checked on the layout that are not the request's own (a person's hand or
  // seat): read only.
  const own = new Set([...(state.doc.request?.wishes || []), ...(req?.wishes || [])]
    .map((w) => w.text));
  const others = (rep.wishes || []).filter((w) => !own.has(w.text));
  if (others.length) {
    parts.push(node("ul", { id: "checked-wishes" }, ...others.map((w) => node("li", {
      className: w.held ? "held" : "not-held",
      textContent: `${w.held ? "held" : "not held"}: “${w.text}” (${w.kind}): ${w.measure}`,
    }))));
  }
  for (const r of req?.relations || []) {
    const rel = typeof r === "string" ? r : `${r.relation}(${[...r.objects,
      ...(r.value == null ? [] : [r.value])].join(", ")})`;
    parts.push(para(`relation asked: ${rel}`));
  }
  if (u.topics?.length) parts.push(para(u.topics.join("; ")));
  if (u.unwanted?.length) parts.push(para(`not wanted: ${u.unwanted.join(", ")}`));
  for (const p of u.placements || []) {
    parts.push(para(`“${p.text}” → ${p.relations.map((r) => `${r[0]}(${r.slice(1).join(", ")})`)
      .join(", ") || "nothing"}`));
  }
  for (const c of u.clauses || []) {
    parts.push(para(`${c.status}: “${c.text}”` +
      (c.readings?.length ? ` → ${c.readings.join("; ")}` : ""),
      c.status === "not understood" ? "clause not-understood" : "clause"));
  }
  for (const n of [...(u.notes || []), ...(rep.planner_notes || [])]) parts.push(para(n));
  box.replaceChildren(...parts);
  const warnings = [...(rep.warnings || []),
    ...(rep.relaxed || []).map((d) => `relaxed ${d.relation[0]}(${d.relation.slice(1)
      .join(", ")}): ${d.why}`)];
  $("warnings").replaceChildren(...warnings.map((t) => Object.assign(
    document.createElement("li"), { textContent: t })));
}

// -- start ----------------------------------------------------------------------------------

async function start() {
  $("arrange").addEventListener("click", arrange);
  $("family").addEventListener("change", (e) => {
    dropCorrection();
    chooseFamily(e.target.value);
  });
  $("instruction").addEventListener("input", dropCorrection);  // the prose speaks again
  $("token").addEventListener("change", (e) => {
    sessionStorage.setItem("setitup-token", e.target.value);
    location.reload();
  });
  try {
    await loadFamilies();
    const saved = new URLSearchParams(location.search).get("layout");
    if (saved) {
      const doc = await call(`/layouts/${encodeURIComponent(saved)}`);
      $("family").value = doc.family;
      $("instruction").value = doc.instruction || "";
      $("objects").value = doc.objects.map((o) => o.name).join("\n");
      state.doc = doc;
      state.id = saved;
      await recheck();
    } else {
      say("ready");
    }
  } catch (err) {
    say(`error: ${err.message}`, "error");
  }
  document.body.dataset.ready = "1";
}

start();
