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

# "make bench-random-holdout": the same bench on seed 3, a held-out set nobody tuned on (made
# after 306720d's budget constant was chosen on seed 1): references by 4x the default's starts
# with every seeding and Ipopt's polish, cells and bounds in bench/random_ref_seed3.txt (its
# header names the command and commit)
.PHONY: bench-random-holdout
bench-random-holdout: $(BENCH_RND)
	./$(BENCH_RND) --ref bench/random_ref_seed3.txt -o $(B)/bench_random_seed3.md $(RANDOM_ARGS)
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
