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
# Seed 7 (8x, made on d1d5d77 before the wide start layer of 1217139): that layer was chosen on
# seeds 1, 3, 4, 5 with start seeds 0 and 1, then measured once on seeds 6 and 7 against the
# old code. After that measurement the references of seeds 6 and 7 were deepened with the new
# starts (--make-ref --from, --deep 8), which kept the stored point wherever it was lower.
# A new set for the next change, made before it: bench_random --make-ref
# bench/random_ref_seed8.txt --seed 8 --cells 60 --deep 8 --threads 2 (4 to 8 minutes here).
HOLDOUT_SEEDS ?= 3 4 5 6 7
.PHONY: bench-random-holdout bench-random-pool
bench-random-holdout: $(BENCH_RND)
	@for s in $(HOLDOUT_SEEDS); do \
	  ./$(BENCH_RND) --ref bench/random_ref_seed$$s.txt -o $(B)/bench_random_seed$$s.md $(RANDOM_ARGS) || exit 1; \
	done
BENCH_EXTRA += bench-random-holdout

# "make bench-random-pool": one draw of the starts is luck on a landscape with many basins (a
# cell found by start seed 0 can be missed by start seed 1); this runs every held-out set with
# each of START_SEEDS (--start-seed) and judges all runs against the lowest J any of them or
# the stored references found (bench/pool_random.py). About 6 minutes here; not in make bench.
START_SEEDS ?= 0 1
bench-random-pool: $(BENCH_RND)
	@for s in $(HOLDOUT_SEEDS); do for x in $(START_SEEDS); do \
	  ./$(BENCH_RND) --ref bench/random_ref_seed$$s.txt --start-seed $$x \
	    -o $(B)/bench_random_pool_s$$s.x$$x.md $(RANDOM_ARGS) > /dev/null || exit 1; \
	done; done
	python3 bench/pool_random.py default $(foreach s,$(HOLDOUT_SEEDS),$(foreach x,$(START_SEEDS),$(B)/bench_random_pool_s$(s).x$(x).md))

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
