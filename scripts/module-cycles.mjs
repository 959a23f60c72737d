#!/usr/bin/env node
// No import cycle between a crate's top-level modules (ARCHITECTURE.md's invariant): reads every
// `crate::a` path (and `use crate::{a, b}` groups) in each crate's src/, outside its test
// modules and comments, and fails naming each circle found. Modules inside one folder may know
// each other; lib.rs, main.rs and bin/ are the crate's roots and import whom they like.
//
// usage: node scripts/module-cycles.mjs [CRATE_SRC_DIR...]   (default: crates/*/src)
import { readdirSync, readFileSync, statSync } from "node:fs";
import { join, relative, sep } from "node:path";

function files(dir) {
  return readdirSync(dir).flatMap((name) => {
    const p = join(dir, name);
    return statSync(p).isDirectory() ? files(p) : p.endsWith(".rs") ? [p] : [];
  });
}

/** The top-level module `path` belongs to, or null for the crate's roots. */
function topModule(src, path) {
  const first = relative(src, path).split(sep)[0].replace(/\.rs$/, "");
  return ["lib", "main", "bin"].includes(first) ? null : first;
}

/** Edges module -> modules it names, with a file that names each. */
export function imports(src) {
  const graph = new Map();
  for (const path of files(src)) {
    const from = topModule(src, path);
    if (from === null) continue;
    const text = readFileSync(path, "utf8")
      .replace(/#\[cfg\(test\)\]\s*mod tests\s*\{[\s\S]*/, "")
      .replace(/\/\/[^\n]*/g, "");
    const named = new Set([...text.matchAll(/\bcrate::([a-z_][a-z0-9_]*)/g)].map((m) => m[1]));
    for (const group of text.matchAll(/\bcrate::\{([^}]*)\}/g)) {
      for (const m of group[1].matchAll(/(?:^|[,{\s])([a-z_][a-z0-9_]*)/g)) named.add(m[1]);
    }
    named.delete(from);
    named.delete("self");
    if (!graph.has(from)) graph.set(from, new Map());
    for (const to of named) if (!graph.get(from).has(to)) graph.get(from).set(to, relative(src, path));
  }
  return graph;
}

/** The strongly connected components of more than one module (Tarjan). */
export function cycles(graph) {
  const index = new Map(), low = new Map(), stack = [], on = new Set(), found = [];
  let n = 0;
  const visit = (v) => {
    index.set(v, n); low.set(v, n); n += 1; stack.push(v); on.add(v);
    for (const w of (graph.get(v) ?? new Map()).keys()) {
      if (!index.has(w)) { visit(w); low.set(v, Math.min(low.get(v), low.get(w))); }
      else if (on.has(w)) low.set(v, Math.min(low.get(v), index.get(w)));
    }
    if (low.get(v) === index.get(v)) {
      const c = [];
      for (;;) { const w = stack.pop(); on.delete(w); c.push(w); if (w === v) break; }
      if (c.length > 1) found.push(c.sort());
    }
  };
  for (const v of graph.keys()) if (!index.has(v)) visit(v);
  return found;
}

const dirs = process.argv.slice(2);
const srcs = dirs.length ? dirs : readdirSync("crates").map((c) => join("crates", c, "src"));
let bad = 0;
for (const src of srcs) {
  const graph = imports(src);
  for (const c of cycles(graph)) {
    bad += 1;
    const edges = c.flatMap((a) => c.filter((b) => graph.get(a)?.has(b)).map((b) => `  ${a} -> ${b} (${graph.get(a).get(b)})`));
    console.error(`${src}: an import cycle ${c.join(" <-> ")}:\n${edges.join("\n")}`);
  }
}
if (bad) process.exit(1);
console.log(`no import cycle between the top-level modules of ${srcs.join(", ")}`);
