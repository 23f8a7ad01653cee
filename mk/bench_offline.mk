# mk/bench_offline.mk - the Ipopt cross-check's build flag and "make bench-offline" (the optimiser
# bench matrix: both backends side by side, markdown table to stdout and build/bench_offline.md).
# Knobs: BENCH_ARGS= passed to the bench program (--help lists them).

.PHONY: bench-offline

# Test programs are compiled straight from tests/*.c: tell test_ipopt that the backend is in.

BENCH_OFF := $(B)/bench/bench_offline
BENCH_ARGS ?=
$(BENCH_OFF): bench/bench_offline.c $(LIBOFF) $(LIBSWING)
	@mkdir -p $(dir $@)
	$(CC) $(ALLCFLAGS) $(IPOPT_DEF) -o $@ $< $(LIBOFF) $(LIBSWING) $(IPOPT_LIBS) $(LDLIBS) -lpthread

bench-offline: $(BENCH_OFF)
	@$(if $(IPOPT_DEF),,echo "bench-offline: Ipopt not found (pkg-config ipopt): built-in solver only";)
	./$(BENCH_OFF) -o $(B)/bench_offline.md $(BENCH_ARGS)

BENCH_EXTRA += bench-offline

# ---- issue 13: the time objective against a brute-force scan of fixed-t_f feasibility ----------
.PHONY: bench-mintime
BENCH_MINTIME := $(B)/bench/bench_mintime
MINTIME_TASK ?= bench/shoulder_mintime.task
$(BENCH_MINTIME): bench/bench_mintime.c $(LIBOFF) $(LIBSWING)
	@mkdir -p $(dir $@)
	$(CC) $(ALLCFLAGS) $(IPOPT_DEF) -o $@ $< $(LIBOFF) $(LIBSWING) $(IPOPT_LIBS) $(LDLIBS) -lpthread
bench-mintime: $(BENCH_MINTIME)
	./$(BENCH_MINTIME) $(MINTIME_TASK) $(MINTIME_ARGS)
BENCH_EXTRA += bench-mintime
