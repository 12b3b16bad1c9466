# Every target creates and uses the local virtual environment .venv on its own.
PYTHON ?= python3.11
VENV := .venv
BIN := $(VENV)/bin
STAMP_RUN := $(VENV)/.installed-run
STAMP_DEV := $(VENV)/.installed-dev
OUT ?= results

.PHONY: demo test bench lint clean install dev kernels paper batch batch-expected regress regress-update

$(BIN)/python:
	@command -v $(PYTHON) >/dev/null 2>&1 || { echo "need $(PYTHON) on PATH (or make PYTHON=python3)"; exit 1; }
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip

$(STAMP_RUN): pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install --quiet -e .
	@touch $@

$(STAMP_DEV): pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install --quiet -e '.[dev]'
	@touch $@ $(STAMP_RUN)

install: $(STAMP_RUN) kernels
dev: $(STAMP_DEV) kernels

## The kernels compiled ahead of time for the current sources (airship_cli/kernels/_aot_<hash>*.so: about a
## minute after a kernel source changed, an instant check otherwise); the CLI then starts without numba.
## Without a C compiler the kernels stay just in time (numba's on-disk cache): that does not stop a target.
kernels: | $(STAMP_RUN)
	@$(BIN)/python -m airship_cli.kernels.build || echo "kernels: staying just in time"
demo test bench paper batch batch-expected regress regress-update: kernels

CONTINUATIONS := straight_level level_turn ascend_min_time ascend_helical ascend_speed descend_speed descend_helical
EXAMPLES := lorenz lorenz_trivial brusselator
SIMULATIONS := level_to_turn ascend descend
CYCLES := straight_level level_turn lorenz hopf_normal_form
ENVELOPES := straight_level_density level_turn_beta level_turn_beta_rudder ascend_min_time_gamma

## The main job: the paper's study end to end (continuation of every maneuver, open-loop flights of
## the designed maneuvers, figures) into $(OUT)/. A flight that departs is reported (exit 1) and the
## study goes on; invalid input (exit 2) stops it.
demo: $(STAMP_RUN)
	$(BIN)/airship --version
	@mkdir -p $(OUT)/figures
	@for s in $(CONTINUATIONS); do \
	  echo "== airship continue scenarios/$$s.yaml"; \
	  $(BIN)/airship continue scenarios/$$s.yaml -o $(OUT)/$$s.h5 --overwrite || exit 1; \
	done
	@for s in $(EXAMPLES); do \
	  $(BIN)/airship continue scenarios/examples/$$s.yaml -o $(OUT)/$$s.h5 --overwrite -q || exit 1; \
	done
	@for s in $(CYCLES); do \
	  echo "== airship continue scenarios/cycles/$$s.yaml (limit cycles from its Hopf point)"; \
	  $(BIN)/airship continue scenarios/cycles/$$s.yaml -o $(OUT)/cycles_$$s.h5 --overwrite -q || exit 1; \
	done
	@for s in $(ENVELOPES); do \
	  echo "== airship continue scenarios/envelopes/$$s.yaml (curves in two parameters)"; \
	  $(BIN)/airship continue scenarios/envelopes/$$s.yaml -o $(OUT)/envelope_$$s.h5 --overwrite -q || exit 1; \
	done
	@for s in $(SIMULATIONS); do \
	  echo "== airship simulate scenarios/$$s.yaml"; \
	  $(BIN)/airship simulate scenarios/$$s.yaml -o $(OUT)/$$s.h5 --overwrite; rc=$$?; \
	  [ $$rc -le 1 ] || exit $$rc; \
	done
	@echo "== airship batch scenarios/sweeps/beta_envelope.yaml (turn envelope over the sideslip)"
	$(BIN)/airship batch scenarios/sweeps/beta_envelope.yaml -o $(OUT)/beta_envelope --rerun -q
	@for s in $(CONTINUATIONS) $(EXAMPLES) $(SIMULATIONS); do \
	  [ -f $(OUT)/$$s.h5 ] || continue; \
	  $(BIN)/airship plot $(OUT)/$$s.h5 -o $(OUT)/figures --overwrite || exit 1; \
	done
	@for s in $(CYCLES); do \
	  $(BIN)/airship plot $(OUT)/cycles_$$s.h5 -o $(OUT)/figures --overwrite || exit 1; \
	done
	@for s in $(ENVELOPES); do \
	  $(BIN)/airship plot $(OUT)/envelope_$$s.h5 -o $(OUT)/figures --overwrite || exit 1; \
	done
	$(BIN)/airship plot $(OUT)/beta_envelope/summary.h5 --figure envelope -o $(OUT)/figures/beta_envelope.png --overwrite
	@echo "results in $(OUT)/, figures in $(OUT)/figures/"

## The paper-reproduction report: docs/paper-reproduction.md, docs/figures/paper/, reference/reproduction.yaml.
paper: $(STAMP_RUN)
	$(BIN)/python -m airship_cli.calibration.report

## Regression suite: every shipped scenario through `airship batch`, checked against scenarios/expected.yaml.
BATCH_SCENARIOS = $(filter-out scenarios/expected.yaml,$(wildcard scenarios/*.yaml)) $(wildcard scenarios/examples/*.yaml)
batch: $(STAMP_RUN)
	$(BIN)/airship batch $(BATCH_SCENARIOS) -o $(OUT)/batch --rerun --check scenarios/expected.yaml

## Regenerate scenarios/expected.yaml from fresh runs (after a vehicle calibration or a scenario change).
batch-expected: $(STAMP_RUN)
	$(BIN)/airship batch $(BATCH_SCENARIOS) -o $(OUT)/batch --rerun --write-expected scenarios/expected.yaml --overwrite

## Golden results: every shipped scenario, flight and sweep against its stored copy in tests/golden/
## (rtol 1e-9); prints what moved and exits 1 on any difference. Run after every refactor.
regress: $(STAMP_DEV)
	$(BIN)/python -m tests.golden.regress

## Rewrite the goldens of the cases that moved (after a deliberate change); `git diff tests/golden` shows what.
regress-update: $(STAMP_DEV)
	$(BIN)/python -m tests.golden.regress --update

## The whole test suite.
test: $(STAMP_DEV)
	$(BIN)/python -m pytest -q -m "not slow"

## Benchmarks (ratios against baselines measured in the same run).
bench: $(STAMP_DEV)
	$(BIN)/python benchmarks/run.py

## Style (ruff) and the layer contracts of pyproject.toml [tool.importlinter] (docs/architecture.md).
lint: $(STAMP_DEV)
	$(BIN)/ruff check airship_cli tests benchmarks
	$(BIN)/lint-imports --no-cache --no-logo

clean:
	rm -rf $(VENV) $(OUT) .pytest_cache .ruff_cache *.egg-info
