# mk/bench_random.mk - "make bench-random": the randomised task bench of issue 11 (seeded random
# models, boundary states and binding limits, the default's delivered J against the reference
# stored in bench/random_ref.txt: both per-tick verified, t_f snapped). Markdown to stdout and
# build/bench_random.md; any better deliverable point found goes to build/random_ref.txt.
# Knobs: RANDOM_ARGS= passed to the bench program (--help lists them).
# "make bench-random-ref" recomputes the references through the default's delivery path (the
# stored points re-delivered, 16x the default starts, Ipopt polishes; cells and bounds kept) and
# merges the result into the committed file, lowest deliverable J per cell: about an hour of the
# two cores here; the committed file says which command and commit made it.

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
	nice -n 10 ./$(BENCH_RND) --make-ref $(B)/random_ref_deep.txt --from bench/random_ref.txt --deep 16 --threads 2
	./$(BENCH_RND) --merge bench/random_ref.txt bench/random_ref.txt $(B)/random_ref_deep.txt

BENCH_EXTRA += bench-random

# "make bench-random-holdout": the same bench on more seeds, each made before the optimiser
# change it was then used to judge (cells and bounds in bench/random_ref_seed<S>.txt, its header
# names the command and commit): seed 3 (4x references, made after 306720d's budget was chosen
# on seed 1; seen since 2026-12-24), seed 4 (8x, made on 0370e5b; seen while choosing between
# the continuation variants of ef1bb2c), seed 5 (8x, made on 27c14b4, offline code as 0370e5b;
# measured ef1bb2c, then seen in diagnosis runs), seed 6 (8x, made on 41cd826: measured once,
# old against new, not used for any choice). Seeds 4 and 5 were also used on 2026-12-24 to try
# soft-phase weights 1e4 .. 1e6 (not taken: cells traded places across seeds 1, 3, 4, 5).
# A new set for the next change, made before it: bench_random --make-ref
# bench/random_ref_seed7.txt --seed 7 --cells 60 --deep 8 --threads 2 (4 to 8 minutes here).
HOLDOUT_SEEDS ?= 3 4 5 6
.PHONY: bench-random-holdout
bench-random-holdout: $(BENCH_RND)
	@for s in $(HOLDOUT_SEEDS); do \
	  ./$(BENCH_RND) --ref bench/random_ref_seed$$s.txt -o $(B)/bench_random_seed$$s.md $(RANDOM_ARGS) || exit 1; \
	done
BENCH_EXTRA += bench-random-holdout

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
