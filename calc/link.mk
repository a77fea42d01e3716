# calc/link.mk: filled in by its issue; empty targets until then.
.PHONY: link-all link-test link-bench link-fuzz link-clean link-install
link-all:
link-test:
link-bench:
link-fuzz:
link-clean:
link-install:
