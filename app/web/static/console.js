// The minidiarc web console: a page over the JSON API of app/web/server.py.
// Every text from the robot, the store or a person is put in the page with textContent, never as HTML.
"use strict";

const state = { speaker: "brad", mayChange: false, selected: null, version: null, goals: new Map() };

function $(id) { return document.getElementById(id); }

function el(tag, attrs, ...children) {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (k === "class") node.className = v;
    else if (k === "text") node.textContent = v;
    else if (k.startsWith("on")) node.addEventListener(k.slice(2), v);
    else node.setAttribute(k, v);
  }
  for (const c of children) node.append(c);
  return node;
}

async function api(method, path, body) {
  const options = { method, headers: {}, credentials: "same-origin" };
  if (body !== undefined) {
    options.headers["Content-Type"] = "application/json";
    options.body = JSON.stringify(body);
  }
  const response = await fetch(path, options);
  let data = {};
  try { data = await response.json(); } catch (e) { data = { error: response.statusText }; }
  return { status: response.status, ok: response.ok, data };
}

// --- speaker and role -------------------------------------------------------------------------------

async function setSpeaker(name) {
  state.speaker = name.trim().toLowerCase() || "brad";
  localStorage.setItem("minidiarc.speaker", state.speaker);
  const r = await api("GET", "/api/role?speaker=" + encodeURIComponent(state.speaker));
  const badge = $("role");
  if (r.ok) {
    state.mayChange = !!r.data.may_change;
    badge.textContent = r.data.role;
    badge.className = "badge " + (state.mayChange ? "supervisor" : "user");
  } else {
    state.mayChange = false;
    badge.textContent = r.data.error || "unknown speaker";
    badge.className = "badge off";
  }
  showActions();
}

function showActions() {
  const show = state.mayChange && state.selected !== null;
  $("undo").hidden = !show;
  $("use-old").hidden = !show;
}

// --- chat -----------------------------------------------------------------------------------------

function chatLine(kind, who, text) {
  const item = el("li", { class: kind }, el("span", { class: "who", text: who }), document.createTextNode(text));
  $("chat").append(item);
  item.scrollIntoView({ block: "end" });
  return item;
}

function robotSays(item, text, ok) {
  item.className = "robot" + (ok ? "" : " fail");
  item.replaceChildren(el("span", { class: "who", text: "robot" }), document.createTextNode(text));
  item.scrollIntoView({ block: "end" });
}

async function say(event) {
  event.preventDefault();
  const input = $("say-text");
  const text = input.value.trim();
  if (!text) return;
  input.value = "";
  chatLine("person", state.speaker, text);
  const pending = chatLine("robot pending", "robot", "…");
  const r = await api("POST", "/api/say", { speaker: state.speaker, text });
  robotSays(pending, r.data.text || r.data.error || "(no answer)", r.ok && r.data.ok);
  if (r.data.changed && r.data.changed === state.selected) openScript(state.selected, null);
  loadBeliefs();
}

async function stop() {
  const r = await api("POST", "/api/stop", {});
  chatLine("note", "", r.ok ? "(stopping)" : (r.data.error || "could not stop"));
}

async function resetScene() {
  const r = await api("POST", "/api/reset", {});
  chatLine("note", "", r.ok ? r.data.text : (r.data.error || "could not put everything back"));
  loadPicture();
}

// --- camera ---------------------------------------------------------------------------------------

function showPicture(seq, labels, width, height) {
  const img = $("camera-img");
  img.src = "/api/picture.png?seq=" + seq;
  img.dataset.seq = seq;
  $("picture-seq").textContent = "picture " + seq;
  const box = $("camera-labels");
  box.replaceChildren();
  // labels sit just above what they name; one that would cover another moves up until it is clear
  const scale = box.clientWidth / width || 1, placed = [];
  for (const l of (labels || []).slice().sort((a, b) => b.y - a.y)) {
    const span = el("span", { text: l.name });
    box.append(span);
    const w = span.offsetWidth, h = span.offsetHeight;
    let x = Math.max(0, Math.min(box.clientWidth - w, l.x * scale - w / 2)), y = l.y * scale - h - 2;
    for (let tries = 0; tries < 12 && placed.some(p => x < p.x + p.w && p.x < x + w && y < p.y + p.h && p.y < y + h); tries++) {
      y -= h + 1;
    }
    y = Math.max(0, y);
    placed.push({ x, y, w, h });
    span.style.left = x + "px";
    span.style.top = y + "px";
    const dot = el("i", { title: l.name });      // the exact place the label names
    dot.style.left = l.x * scale + "px";
    dot.style.top = l.y * scale + "px";
    box.append(dot);
  }
}

async function loadPicture() {
  const r = await api("GET", "/api/picture");
  if (r.ok) showPicture(r.data.seq, r.data.labels, r.data.width, r.data.height);
}

// --- goals and beliefs ----------------------------------------------------------------------------

function showNoGoals() {
  if (!state.goals.size) {
    $("goals").tBodies[0].replaceChildren(el("tr", {}, el("td", { colspan: "5", class: "hint", text: "nothing asked yet" })));
  }
}

function showGoal(g) {
  state.goals.set(g.id, g);
  const rows = [...state.goals.values()].slice(-12).reverse();
  $("goals").tBodies[0].replaceChildren(...rows.map(goal => el("tr", { "data-id": goal.id },
    el("td", { text: goal.id }), el("td", { text: goal.speaker || "" }),
    el("td", {}, goal.utterance ? el("span", { text: goal.utterance }) : el("code", { text: goal.goal || "" })),
    el("td", { class: "status status-" + goal.status, text: goal.status }),
    el("td", { text: goal.english || "" }))));
  const busy = [...state.goals.values()].some(x => x.status === "running" || x.status === "accepted");
  $("stop").disabled = !busy;
}

async function loadGoals() {
  const r = await api("GET", "/api/goals");
  if (r.ok) for (const g of r.data.goals) showGoal(g);
  showNoGoals();
}

async function loadBeliefs() {
  const r = await api("GET", "/api/beliefs");
  if (!r.ok) return;
  const list = $("beliefs");
  list.replaceChildren(...r.data.facts.map(f => el("li", { text: f })));
  if (!r.data.facts.length) list.append(el("li", { class: "hint", text: "nothing in particular" }));
}

// --- skills ---------------------------------------------------------------------------------------

async function loadScripts() {
  const r = await api("GET", "/api/scripts");
  if (!r.ok) return;
  const button = s => el("li", {}, el("button", {
    type: "button", "data-name": s.name,
    title: s.head + (s.versions > 1 ? ` (${s.versions} versions)` : "") +
      (s.primitive && !s.performable ? " (this body cannot do it)" : ""),
    class: [s.primitive ? "primitive" : "", s.primitive && !s.performable ? "unable" : "",
            s.name === state.selected ? "selected" : ""].join(" "),
    text: s.name + (s.versions > 1 ? ` ·${s.versions}` : ""), onclick: () => openScript(s.name, null) }));
  const scripts = r.data.scripts.filter(s => !s.primitive), primitives = r.data.scripts.filter(s => s.primitive);
  $("scripts").replaceChildren(...scripts.map(button),
    el("li", { class: "divider", text: "primitives" }), ...primitives.map(button));
}

function scriptTable(script, depth) {
  const table = el("table", { class: "paper" });
  for (const row of script.rows) {
    const cell = el("td");
    if (row.label === "Steps") {
      script.steps.forEach(step => cell.append(stepLine(step, depth)));
    } else {
      for (const line of row.lines) cell.append(el("div", { text: line }));
    }
    if (!cell.childNodes.length) cell.append(el("div", { class: "none", text: "–" }));
    table.append(el("tr", {}, el("th", { text: row.label }), cell));
  }
  return table;
}

function stepLine(step, depth) {
  const line = el("div", { class: "step" });
  if (step.calls && depth < 6) {
    const sub = el("div", { class: "sub", hidden: "" });
    const button = el("button", { class: "expand", type: "button", title: "show " + step.calls, text: "▸" });
    button.addEventListener("click", async () => {
      if (!sub.hidden) { sub.hidden = true; button.textContent = "▸"; return; }
      if (!sub.childNodes.length) {
        const r = await api("GET", "/api/scripts/" + encodeURIComponent(step.calls));
        sub.append(r.ok ? scriptTable(r.data, depth + 1) : el("p", { class: "error", text: r.data.error }));
      }
      sub.hidden = false; button.textContent = "▾";
    });
    line.append(button, document.createTextNode(step.text), sub);
  } else {
    line.append(document.createTextNode(step.text));
  }
  return line;
}

function diffBlock(lines) {
  return el("div", { class: "diff" }, ...lines.map(l => el("div", {
    class: l.startsWith("+") ? "add" : l.startsWith("-") ? "del" : l.startsWith("@@") ? "hunk" : "", text: l })));
}

async function openScript(name, version) {
  $("script-hint").hidden = true;
  state.selected = name;
  state.version = version;
  const query = version ? "?version=" + version : "";
  const [s, h] = await Promise.all([api("GET", "/api/scripts/" + encodeURIComponent(name) + query),
                                    api("GET", "/api/history/" + encodeURIComponent(name))]);
  const error = $("script-error");
  if (!s.ok) {
    $("script-view").hidden = true;
    error.hidden = false;
    error.textContent = s.data.error;
    state.selected = null;
    showActions();
    return;
  }
  error.hidden = true;
  $("script-view").hidden = false;
  $("script-title").textContent = name;
  const select = $("version");
  select.replaceChildren(...s.data.versions.map(n => el("option", {
    value: n, text: n + (n === s.data.current ? " (current)" : "") })));
  select.value = String(s.data.version);
  $("script-table").replaceWith(Object.assign(scriptTable(s.data, 0), { id: "script-table" }));
  const history = $("history");
  history.replaceChildren();
  if (h.ok) {
    for (const r of h.data.records.slice().reverse()) {
      const when = r.time ? new Date(r.time * 1000).toLocaleString() : "";
      const item = el("li", { "data-event": r.event },
        el("div", { class: "meta", text: r.what + (when ? " · " + when : "") }));
      if (r.speaker || r.utterance) {
        item.append(el("div", {}, r.speaker ? el("strong", { text: r.speaker + ": " }) : "",
          r.utterance ? el("span", { class: "said", text: "“" + r.utterance + "”" }) : ""));
      }
      if (r.diff.length) item.append(diffBlock(r.diff));
      history.append(item);
    }
  }
  await loadScripts();
  showActions();
}

async function restore(how) {
  if (!state.selected) return;
  const r = await api("POST", how === "undo" ? "/api/undo" : "/api/use-old", { speaker: state.speaker, name: state.selected });
  robotSays(chatLine("robot", "robot", ""), r.data.text || r.data.error || "(no answer)", r.ok && r.data.ok);
  openScript(state.selected, null);
}

// --- events ---------------------------------------------------------------------------------------

function listen() {
  const source = new EventSource("/api/events");
  source.onopen = () => {   // (again after a reconnection: catch up on what was missed)
    $("connection").textContent = "live"; $("connection").className = "badge on";
    loadGoals(); loadPicture(); loadBeliefs();
  };
  source.onerror = () => { $("connection").textContent = "reconnecting"; $("connection").className = "badge off"; };
  source.addEventListener("picture", e => { const p = JSON.parse(e.data); showPicture(p.seq, p.labels, p.width, p.height); });
  source.addEventListener("goal", e => {
    const g = JSON.parse(e.data).goal;
    showGoal(g);
    if (["succeeded", "failed", "cancelled"].includes(g.status)) loadBeliefs();
  });
  source.addEventListener("changed", e => {
    const c = JSON.parse(e.data);
    loadScripts();
    if (c.name === state.selected) openScript(c.name, null);
  });
}

async function start() {
  const info = await api("GET", "/api/info");
  if (info.ok) { $("agent").textContent = info.data.agent; document.title = info.data.title; }
  const speaker = localStorage.getItem("minidiarc.speaker") || (info.ok && info.data.speaker) || "brad";
  $("speaker").value = speaker;
  $("speaker").addEventListener("change", e => setSpeaker(e.target.value));
  $("say-form").addEventListener("submit", say);
  $("stop").addEventListener("click", stop);
  $("reset").addEventListener("click", resetScene);
  $("undo").addEventListener("click", () => restore("undo"));
  $("use-old").addEventListener("click", () => restore("use-old"));
  $("version").addEventListener("change", e => openScript(state.selected, Number(e.target.value)));
  listen();
  await Promise.all([setSpeaker(speaker), loadPicture(), loadGoals(), loadBeliefs(), loadScripts()]);
}

document.addEventListener("DOMContentLoaded", start);
