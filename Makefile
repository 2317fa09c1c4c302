# rigkit set-up and the two entry points: `make demo` and `make test`.
# Both create .venv in the repository and install everything they need,
# including the Debian packages (SuiteSparse for CHOLMOD, Chromium for the
# browser tests) and the npm tools (glTF validator, Playwright).

PY      ?= python3
VENV    := .venv
STAMP   := $(VENV)/.rigkit-installed
NPMSTAMP := node_modules/.rigkit-installed
SUDO    := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

.PHONY: demo test lint typecheck bench system clean

system:
	@missing=""; \
	[ -f /usr/include/suitesparse/cholmod.h ] || missing="$$missing libsuitesparse-dev"; \
	command -v chromium >/dev/null || missing="$$missing chromium"; \
	command -v node >/dev/null || missing="$$missing nodejs"; \
	command -v npm >/dev/null || missing="$$missing npm"; \
	[ -e /usr/lib/x86_64-linux-gnu/openblas-pthread ] || [ "$$(uname -m)" != x86_64 ] || missing="$$missing libopenblas0-pthread"; \
	if [ -n "$$missing" ]; then echo "apt-get install:$$missing"; \
	  $(SUDO) apt-get update -qq && DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq $$missing; fi

$(STAMP): pyproject.toml constraints.txt | system
	$(PY) -m venv $(VENV)
	$(VENV)/bin/pip install -q --upgrade pip
	$(VENV)/bin/pip install -q -e '.[all,dev]' -c constraints.txt
	touch $(STAMP)

$(NPMSTAMP): package.json web/package.json web/package-lock.json | system
	npm install --no-audit --no-fund --loglevel=error
	cd web && npm ci --no-audit --no-fund --loglevel=error
	touch $(NPMSTAMP)

# the web studio's front end, built from web/src into src/rigkit/web/static
# (the shipped bundle, without the browser tests' hooks: they build their own)
WEBSTAMP := src/rigkit/web/static/.built
$(WEBSTAMP): $(NPMSTAMP) $(wildcard web/src/*.* web/src/tools/*.js web/scripts/*)
	cd web && npm run build
	touch $(WEBSTAMP)

# the front end's JavaScript type-checked (// @ts-check, JSDoc types; web/tsconfig.json)
typecheck: $(NPMSTAMP)
	cd web && npm run --silent typecheck

demo: $(STAMP)
	$(VENV)/bin/rigkit demo -o out/demo

# the architecture's checkable rules (docs/architecture.md): layers and cycles,
# unused names and arguments
lint: $(STAMP)
	$(VENV)/bin/ruff check src tests bench
	$(VENV)/bin/vulture src tests bench vulture_whitelist.py --min-confidence 60
	$(VENV)/bin/lint-imports --no-cache

test: $(STAMP) $(WEBSTAMP) lint typecheck
	$(VENV)/bin/python -m pytest

bench: $(STAMP)
	$(VENV)/bin/python bench/skinning.py

clean:
	rm -rf $(VENV) node_modules web/node_modules src/rigkit/web/static out
