# mk/bench_random.mk - "make bench-random": the randomised task bench of issue 11 (seeded random
# models, boundary states and binding limits, the default against the deep reference stored in
# bench/random_ref.txt). Markdown to stdout and build/bench_random.md.
# Knobs: RANDOM_ARGS= passed to the bench program (--help lists them).
# "make bench-random-ref" recomputes the reference (16x the default starts, both backends):
# about an hour of one core here; the committed file says which command made it.

.PHONY: bench-random bench-random-ref

BENCH_RND := $(B)/bench/bench_random
RANDOM_ARGS ?=
$(BENCH_RND): bench/bench_random.c bench/random_cells.h $(LIBOFF) $(LIBSWING)
	@mkdir -p $(dir $@)
	$(CC) $(ALLCFLAGS) $(IPOPT_DEF) -Ibench -o $@ $< $(LIBOFF) $(LIBSWING) $(IPOPT_LIBS) $(LDLIBS) -lpthread

bench-random: $(BENCH_RND)
	@test -f bench/random_ref.txt || { echo "bench-random: bench/random_ref.txt missing (make bench-random-ref)"; exit 1; }
	./$(BENCH_RND) --ref bench/random_ref.txt -o $(B)/bench_random.md $(RANDOM_ARGS)

bench-random-ref: $(BENCH_RND)
	./$(BENCH_RND) --make-ref bench/random_ref.txt --seed 1 --cells 60 --deep 16

BENCH_EXTRA += bench-random

# "make bench-sweep": J(n) for the shoulder task at n_ctrl 6..32 next to a fine reference
# (the n = 32 optimum refined exactly to 61 points and re-optimised by both backends).
.PHONY: bench-sweep
BENCH_SWP := $(B)/bench/bench_sweep
$(BENCH_SWP): bench/bench_sweep.c $(LIBOFF) $(LIBSWING)
	@mkdir -p $(dir $@)
	$(CC) $(ALLCFLAGS) $(IPOPT_DEF) -o $@ $< $(LIBOFF) $(LIBSWING) $(IPOPT_LIBS) $(LDLIBS) -lpthread

bench-sweep: $(BENCH_SWP)
	./$(BENCH_SWP) -o $(B)/bench_sweep.md

BENCH_EXTRA += bench-sweep
