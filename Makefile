# Convenience targets; the build itself is CMake (scripts/build).
.PHONY: build test paper paper-quick
build:
	scripts/build
test:
	scripts/test
paper: build
	$(MAKE) -C paper CAPSIM=$(CURDIR)/build/capsim
paper-quick: build
	$(MAKE) -C paper QUICK=1 CAPSIM=$(CURDIR)/build/capsim
