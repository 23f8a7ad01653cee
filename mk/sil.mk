# mk/sil.mk - SIL: plant + runtime closed-loop tests (tests/rt_sil*.c, built per scalar type by
# the Makefile) and the gain study. rt_sil_gen compiles the real generated headers of both
# shipped tasks, so they are made first (the same command as "make offline TASK=<task>").
# "make sil-gains" prints the gain study of docs/sil.md (also part of "make bench").

.PHONY: sil-gains

SIL_GEN_H := $(GEN)/swing_gen_shoulder.h $(GEN)/swing_gen_throw.h $(GEN)/swing_gen_throw_target.h

$(GEN)/swing_gen_%.h: tasks/%.task $(TOOL)
	@mkdir -p $(GEN)
	$(TOOL) $< -o $@ -q

$(foreach s,double float q16,$(B)/tests/$(s)/rt_sil_gen $(B)/tests/$(s)/rt_sil_enc $(B)/tests/$(s)/rt_sil_throw): $(SIL_GEN_H)
$(foreach s,double float q16,$(B)/tests/$(s)/rt_sil_throw): tests/sil_harness.h
$(foreach s,double float q16,$(B)/tests/$(s)/rt_sil $(B)/tests/$(s)/rt_sil_gen $(B)/tests/$(s)/rt_sil_enc): tests/sil_harness.h

$(B)/sil/sil_gains: tests/sil_gains.c tests/sil_harness.h $(LIBOFF) $(LIBSWING) $(call rtlib,double)
	@mkdir -p $(dir $@)
	$(CC) $(ALLCFLAGS) -Iruntime -Itests -o $@ $< $(LIBOFF) $(LIBSWING) $(call rtlib,double) $(IPOPT_LIBS) $(LDLIBS) -lpthread

sil-gains: $(B)/sil/sil_gains
	./$(B)/sil/sil_gains

BENCH_EXTRA += sil-gains

# "make sil-throw": the throw and the target throw in closed loop, per scalar type (issue 12)
.PHONY: sil-throw
define SIL_THROW_RULE
$(B)/sil/$(1)/sil_throw: tests/sil_throw.c tests/sil_harness.h $(LIBOFF) $(LIBSWING) $(call rtlib,$(1))
	@mkdir -p $$(dir $$@)
	$$(CC) $$(ALLCFLAGS) $$(SCALAR_DEF_$(1)) -Iruntime -Itests -o $$@ $$< $(LIBOFF) $(LIBSWING) $(call rtlib,$(1)) $(IPOPT_LIBS) $(LDLIBS) -lpthread
endef
$(foreach s,double float q16,$(eval $(call SIL_THROW_RULE,$(s))))
sil-throw: $(foreach s,double float q16,$(B)/sil/$(s)/sil_throw)
	for s in double float q16; do ./$(B)/sil/$$s/sil_throw || exit 1; done
