#!/usr/bin/env bash
# Tablet Crushing Lab: build, serve, test, bench, dist. One script. esbuild bundles the shell the
# page loads (tools/bundle.mjs: the sources in www/ stay plain ES modules) and the single file in dist/.
#
#   ./build.sh            build the page (wasm core + JS shell) so that serving the repo root works
#   ./build.sh serve [P]  build, then serve http://127.0.0.1:${P:-8000}/ (or PORT=P)
#   ./build.sh test       everything CI runs: fmt, clippy (host + wasm32), cargo test,
#                         wasm-bindgen-test in headless Chromium, JS unit tests, browser end-to-end
#                         tests (all in Chromium; the cross-engine ones and the fuzzer also in
#                         Firefox ESR and WebKitGTK, under xvfb-run; the passes per engine printed)
#   ./build.sh bench      the performance table (see README); builds the page with --features bench
#   ./build.sh dist       build, then write dist/: the static site (relative paths, any sub-path) and
#                         dist/tablet-crushing-lab.html, one self-contained file (README: Publishing as files),
#                         and the SCORM packages of www/exercises/*.json
#   ./build.sh package F.json  SCORM 1.2 and 2004 packages of an exercise: dist/<name>.scorm12.zip, .scorm2004.zip
#   ./build.sh check F.json…   checks exercise files (every mistake by field; exit 1 if any), natively:
#                         no wasm build, seconds once the native crate is compiled
#
# On a fresh machine it installs what is missing (rustup target, wasm-bindgen CLI at the exact
# version in Cargo.lock, Debian packages, npm ci) and skips whatever is already there.
set -euo pipefail
cd "$(dirname "$0")"

CRATE=tablet_crushing_lab
WASM_TARGET=wasm32-unknown-unknown
PKG_DIR=www/pkg
EXERCISE_PKG_DIR=www/pkg-exercise
STRESS_PKG_DIR=www/pkg-stress
VENDOR_DIR=www/vendor

log() { printf '\033[1m[build.sh]\033[0m %s\n' "$*" >&2; }

apt_updated=0
apt_install() {
  # Installs Debian packages that are missing; apt-get update at most once per run.
  local missing=()
  for p in "$@"; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
  [ ${#missing[@]} -eq 0 ] && return 0
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  if [ $apt_updated -eq 0 ]; then
    log "apt-get update"
    $sudo apt-get update -qq
    apt_updated=1
  fi
  log "apt-get install ${missing[*]}"
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}" >/dev/null
}

ensure_rust() {
  # rustup, then the toolchain rust-toolchain.toml names (with its components and the wasm target).
  if ! command -v rustup >/dev/null 2>&1; then
    [ -x "$HOME/.cargo/bin/rustup" ] || {
      apt_install curl ca-certificates
      # rustup-init itself, as https://sh.rustup.rs would fetch it (that host may be unreachable
      # where the Rust dist server is not); no default toolchain: rust-toolchain.toml names it.
      local init="${RUSTUP_UPDATE_ROOT:-https://static.rust-lang.org/rustup}/dist/$(uname -m)-unknown-linux-gnu/rustup-init"
      log "installing rustup ($init)"
      curl --proto '=https' --tlsv1.2 -sSfL "$init" -o /tmp/rustup-init.$$ ||
        { log "could not download $init: install rustup from https://rustup.rs, then run this again"; exit 1; }
      chmod +x /tmp/rustup-init.$$
      /tmp/rustup-init.$$ -y --no-modify-path --profile minimal --default-toolchain none
      rm -f /tmp/rustup-init.$$
    }
    export PATH="$HOME/.cargo/bin:$PATH"
  fi
  local channel
  channel=$(sed -n 's/^channel = "\(.*\)"$/\1/p' rust-toolchain.toml)
  rustup toolchain list | grep -q "^$channel-" || {
    log "rustup toolchain install $channel (rust-toolchain.toml)"
    rustup toolchain install "$channel" --profile minimal --component rustfmt,clippy --target "$WASM_TARGET"
  }
  rustup target list --installed | grep -qx "$WASM_TARGET" || {
    log "rustup target add $WASM_TARGET"
    rustup target add "$WASM_TARGET"
  }
  for c in rustfmt clippy; do
    rustup component list --installed | grep -q "^$c" || rustup component add "$c"
  done
}

wasm_bindgen_version() {
  # The CLI must equal the wasm-bindgen crate in Cargo.lock exactly.
  awk '/^name = "wasm-bindgen"$/ { getline; gsub(/version = |"/, ""); print; exit }' Cargo.lock
}

ensure_wasm_bindgen() {
  local want have=""
  want=$(wasm_bindgen_version)
  [ -n "$want" ] || { log "no wasm-bindgen in Cargo.lock"; exit 1; }
  command -v wasm-bindgen >/dev/null 2>&1 && have=$(wasm-bindgen --version | awk '{print $2}')
  if [ "$have" != "$want" ]; then
    log "cargo install --locked wasm-bindgen-cli --version $want (a few minutes on 2 cores)"
    # --locked: the CLI's own Cargo.lock, as its release was tested. A registry mirror may lack
    # one of its pinned crates; then, said so, the newest compatible ones.
    cargo install --locked wasm-bindgen-cli --version "$want" --force || {
      log "cargo install --locked failed; installing wasm-bindgen-cli $want with resolved dependencies"
      cargo install wasm-bindgen-cli --version "$want" --force
    }
  fi
}

wasm_opt() {
  # binaryen from npm (pinned in package-lock.json): Debian's wasm-opt 108 cannot parse what
  # current Rust and wasm-bindgen emit (reference types). Optional: without it the page is larger.
  if [ -x node_modules/.bin/wasm-opt ]; then echo node_modules/.bin/wasm-opt
  elif command -v wasm-opt >/dev/null 2>&1; then command -v wasm-opt
  fi
}

ensure_node() {
  # The Node package.json's "engines" asks for (its dev dependencies' floor); said, not guessed at.
  command -v node >/dev/null 2>&1 && command -v npm >/dev/null 2>&1 || apt_install nodejs npm
  local want have
  want=$(sed -n 's/.*"node": ">=\([0-9.]*\)".*/\1/p' package.json)
  have=$(node --version | tr -d v)
  if [ "$(printf '%s\n%s\n' "$want" "$have" | sort -V | head -1)" != "$want" ]; then
    log "Node.js $have is too old: package.json asks for >= $want (playwright-core, scorm-again)."
    log "Install a newer one, e.g. 'nvm install 20' (https://github.com/nvm-sh/nvm) or NodeSource's"
    log "nodejs 20 (https://github.com/nodesource/distributions), then run this again."
    exit 1
  fi
}

ensure_npm() {
  ensure_node
  if [ ! -d node_modules ] || [ package-lock.json -nt node_modules/.package-lock.json ]; then
    log "npm ci"
    npm ci --no-audit --no-fund --loglevel=error
  fi
}

ensure_browser() {
  # Chromium (headless, playwright-core); Firefox ESR and WebKitGTK's WebDriver with MiniBrowser,
  # which run headed under Xvfb (headless Firefox has no WebGL); Mesa's llvmpipe gives them WebGL2.
  apt_install chromium chromium-driver firefox-esr webkit2gtk-driver xvfb xauth libgl1-mesa-dri
}

bindgen_opt() {
  # wasm-bindgen, then wasm-opt, of one module: the page's and the benchmark floor's alike.
  local wasm=$1 out=$2 name=$3 opt
  rm -rf "$out"
  wasm-bindgen --target web --no-typescript --out-dir "$out" "$wasm"
  opt=$(wasm_opt)
  if [ -n "$opt" ]; then
    log "wasm-opt -Oz ($("$opt" --version))"
    # Exactly the features Rust's wasm32 target emits (not --all-features: that lets it use
    # proposals browsers do not ship). A failing wasm-opt is not fatal: the unoptimised module works, only larger.
    # --converge repeats the passes while they still shrink the module (−0.5 KB gzipped on the
    # page's, about 15 s more). --low-memory-unused lets it fold a small constant added to an
    # address into the access's offset (−5.1 KB raw, −1.6 KB gzipped): it assumes no access
    # below 1 KB, which holds in Rust's wasm32 layout, where the 1 MB stack comes first and
    # grows down from 1 048 576 towards 0 (data after it), so only a stack within 1 KB of its
    # overflow reaches there.
    "$opt" -Oz --converge --low-memory-unused --strip-debug --strip-producers \
      --enable-bulk-memory --enable-reference-types --enable-nontrapping-float-to-int \
      --enable-sign-ext --enable-mutable-globals --enable-multivalue \
      "$out/${name}_bg.wasm" -o "$out/${name}_bg.opt.wasm" &&
      mv "$out/${name}_bg.opt.wasm" "$out/${name}_bg.wasm" ||
      { rm -f "$out/${name}_bg.opt.wasm"; log "wasm-opt failed; keeping the unoptimised module"; }
  fi
}

build() {
  # Extra cargo arguments (the bench's --features bench) go to the wasm build.
  ensure_rust
  ensure_wasm_bindgen
  ensure_npm
  log "cargo build --release --target $WASM_TARGET $*"
  cargo build --lib --release --target "$WASM_TARGET" "$@"
  bindgen_opt "target/$WASM_TARGET/release/$CRATE.wasm" "$PKG_DIR" "$CRATE"
  # wasm-bindgen's JS glue is generated, never read: minified like uPlot below (49 → 22 KB,
  # 9.4 → 6.3 KB gzipped), it keeps the page and the German catalogue within 300 KB.
  node_modules/.bin/esbuild "$PKG_DIR/$CRATE.js" --minify --format=esm --log-level=warning \
    --outfile="$PKG_DIR/$CRATE.min.js" && mv "$PKG_DIR/$CRATE.min.js" "$PKG_DIR/$CRATE.js"
  # The exercise player's module (issue 21): the crate's core with the exercise exports and
  # without the page's Lab and renderer, loaded by www/exercise.html only (the lab in its iframe
  # loads www/pkg). Its glue minified as the page's.
  log "cargo build --release --target $WASM_TARGET --features exercise"
  cargo build --lib --release --target "$WASM_TARGET" --features exercise
  bindgen_opt "target/$WASM_TARGET/release/$CRATE.wasm" "$EXERCISE_PKG_DIR" "$CRATE"
  node_modules/.bin/esbuild "$EXERCISE_PKG_DIR/$CRATE.js" --minify --format=esm --log-level=warning \
    --outfile="$EXERCISE_PKG_DIR/$CRATE.min.js" && mv "$EXERCISE_PKG_DIR/$CRATE.min.js" "$EXERCISE_PKG_DIR/$CRATE.js"
  # The stress map's module (issue 34): the fields alone, loaded when the map is switched on
  # (www/stressfield.js); 5 KB of wasm, no allocator, no sine or cosine (src/web/stress.rs).
  log "cargo build --release --target $WASM_TARGET --features stress"
  cargo build --lib --release --target "$WASM_TARGET" --features stress
  bindgen_opt "target/$WASM_TARGET/release/$CRATE.wasm" "$STRESS_PKG_DIR" "$CRATE"
  node_modules/.bin/esbuild "$STRESS_PKG_DIR/$CRATE.js" --minify --format=esm --log-level=warning \
    --outfile="$STRESS_PKG_DIR/$CRATE.min.js" && mv "$STRESS_PKG_DIR/$CRATE.min.js" "$STRESS_PKG_DIR/$CRATE.js"
  # Charting library from npm, served beside the shell. uPlot ships its ES module
  # unminified (41 KB gzipped; 23 KB minified): esbuild minifies it, its licence header kept as a
  # legal comment (/*!), which the shell's bundle keeps too.
  mkdir -p "$VENDOR_DIR"
  node_modules/.bin/esbuild node_modules/uplot/dist/uPlot.esm.js --minify --format=esm --log-level=warning \
    --banner:js="$(sed -n '1,/\*\//p' node_modules/uplot/dist/uPlot.esm.js | sed '1s|^/\*\*|/*!|')" --outfile="$VENDOR_DIR/uPlot.esm.js"
  cp node_modules/uplot/dist/uPlot.min.css "$VENDOR_DIR/"
  # The explanation's math font (www/mathfont.js loads it when the explanation opens), cut to
  # the characters its MathML can show, MATH table kept (tools/mathfont.mjs: 270 → 28 KB).
  node tools/mathfont.mjs
  # The shell and the stylesheets as the page loads them: bundled and minified (tools/bundle.mjs),
  # which also keeps index.html's modulepreload block; under `test` it only checks that block
  # (BUNDLE_CHECK): the tests never rewrite a tracked file.
  node tools/bundle.mjs ${BUNDLE_CHECK:+--check}
  log "built: $(du -b "$PKG_DIR/${CRATE}_bg.wasm" | cut -f1) bytes of wasm"
}

write_dist() {
  # After build: tools/dist.mjs derives the files from index.html and the module graph.
  ensure_npm
  log "dist/ (tools/dist.mjs)"
  node tools/dist.mjs
}

dist() {
  build
  write_dist
  # The SCORM packages of every exercise of the project (issue 21).
  node tools/package.mjs www/exercises/*.json
}

# SCORM 1.2 and 2004 packages of exercise files: dist/<name>.scorm12.zip, dist/<name>.scorm2004.zip.
package() {
  build
  node tools/package.mjs "$@"
}

# Exercise files checked by the player's own parser, natively (issue 32): no wasm build.
check() {
  [ $# -gt 0 ] || { echo "usage: $0 check EXERCISE.json…" >&2; exit 2; }
  ensure_rust
  cargo run --quiet --bin check-exercise -- "$@"
}

serve() {
  local port=${1:-${PORT:-8000}}
  build
  log "serving http://127.0.0.1:$port/  (Ctrl-C to stop)"
  exec python3 -m http.server "$port" --bind 127.0.0.1
}

test_all() {
  ensure_rust
  ensure_browser
  log "cargo fmt --check"
  cargo fmt --all -- --check
  log "clippy (host)"
  cargo clippy --all-targets -- -D warnings
  log "clippy (wasm32)"
  cargo clippy --lib --test web --target "$WASM_TARGET" -- -D warnings
  cargo clippy --lib --target "$WASM_TARGET" --features exercise -- -D warnings
  cargo clippy --lib --target "$WASM_TARGET" --features stress -- -D warnings
  log "native core does not depend on web crates"
  local host leak
  host=$(rustc -vV | sed -n 's/^host: //p')
  leak=$(cargo tree -e normal --target "$host" --prefix none |
    grep -E '^(wasm-bindgen|web-sys|js-sys|three-d|serde-wasm-bindgen) ' || true)
  [ -z "$leak" ] || { log "web crates in the native tree: $leak"; exit 1; }
  log "cargo test"
  cargo test
  BUNDLE_CHECK=1 build
  log "wasm-bindgen-test in headless Chromium"
  CHROMEDRIVER=/usr/bin/chromedriver \
    CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER=wasm-bindgen-test-runner \
    WASM_BINDGEN_TEST_TIMEOUT=120 \
    cargo test --target "$WASM_TARGET" --test web
  write_dist
  log "JS unit tests"; node --test tests/unit/
  log "browser end-to-end tests: Chromium (headless), Firefox ESR and WebKitGTK (under Xvfb)"
  xvfb-run -a -s "-screen 0 1920x1080x24" node tests/e2e/run.mjs
}

build_floor() {
  # The floor of the page benchmark: one three-d mesh, same toolchain and release profile, built
  # into bench/floor/pkg (never into the page). Shares target/ so three-d is compiled once.
  log "cargo build --release --target $WASM_TARGET (bench/floor)"
  cargo build --release --target "$WASM_TARGET" --manifest-path bench/floor/Cargo.toml --target-dir target
  bindgen_opt "target/$WASM_TARGET/release/floor.wasm" bench/floor/pkg floor
}

bench() {
  ensure_rust
  ensure_browser
  # tests/bench/run.mjs calls the bench exports (src/web/bench.rs) on the page's own module
  # instance (the memory figure is the page's), so the page itself is built with them here;
  # a plain ./build.sh builds it without again.
  build --features bench
  build_floor
  node tests/bench/run.mjs
}

case "${1:-build}" in
  build) build ;;
  serve) shift; serve "$@" ;;
  test) test_all ;;
  bench) bench ;;
  dist) dist ;;
  package) shift; package "$@" ;;
  check) shift; check "$@" ;;
  *) echo "usage: $0 [build|serve [port]|test|bench|dist|package FILE.json…|check FILE.json…]" >&2; exit 2 ;;
esac
