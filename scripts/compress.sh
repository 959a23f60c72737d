#!/usr/bin/env sh
# Precompresses the built site: FILE.gz (gzip -9) and, where Node.js is on the PATH,
# FILE.br (Brotli, quality 11) beside every HTML, JS, wasm, CSS and SVG file, for hosts that
# serve precompressed files (nginx gzip_static/brotli_static, Apache's MultiViews). Trunk runs
# it after a release build (Trunk.toml); by hand: scripts/compress.sh DIR.
set -eu
dir=${1:-${TRUNK_STAGING_DIR:-dist}}
# A development build (trunk serve) is served by Trunk itself: nothing to do.
if [ -z "${1:-}" ] && [ "${TRUNK_PROFILE:-release}" != "release" ]; then exit 0; fi
find "$dir" -type f \( -name '*.html' -o -name '*.js' -o -name '*.wasm' -o -name '*.css' -o -name '*.svg' \) |
while IFS= read -r f; do
  gzip -9 -n -k -f "$f"
done
if command -v node >/dev/null 2>&1; then
  node -e '
    const fs = require("fs"), path = require("path"), zlib = require("zlib");
    const walk = (d) => fs.readdirSync(d, { withFileTypes: true }).flatMap((e) => e.isDirectory() ? walk(path.join(d, e.name)) : [path.join(d, e.name)]);
    for (const f of walk(process.argv[1]).filter((f) => /\.(html|js|wasm|css|svg)$/.test(f))) {
      const q = { params: { [zlib.constants.BROTLI_PARAM_QUALITY]: 11, [zlib.constants.BROTLI_PARAM_SIZE_HINT]: fs.statSync(f).size } };
      fs.writeFileSync(f + ".br", zlib.brotliCompressSync(fs.readFileSync(f), q));
    }' "$dir"
fi
