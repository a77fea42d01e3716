# calc/kin.mk: filled in by its issue; empty targets until then.
.PHONY: kin-all kin-test kin-bench kin-fuzz kin-clean kin-install
kin-all:
kin-test:
kin-bench:
kin-fuzz:
kin-clean:
kin-install:
