# The sample pipeline: runs every meshtex program on the embedded samples.
# make -C samples [BIN=../build/bin] [OUT=../build/samples]
BIN ?= ../build/bin
OUT ?= ../build/samples

MESHES := $(OUT)/cube.ply $(OUT)/cube.off $(OUT)/cube.stl $(OUT)/cube.om \
          $(OUT)/cube.drc $(OUT)/cube.glb $(OUT)/cube.gltf $(OUT)/cube-from-glb.obj

all: $(OUT)/cube.info.txt $(OUT)/cube.info.json $(MESHES)
	@echo "sample outputs are in $(abspath $(OUT))"

$(OUT):
	mkdir -p $@

$(OUT)/cube.info.txt: cube.obj | $(OUT)
	$(BIN)/meshtex-info $< > $@

$(OUT)/cube.info.json: cube.obj | $(OUT)
	$(BIN)/meshtex-info --json $< > $@

$(OUT)/cube.%: cube.obj | $(OUT)
	$(BIN)/meshtex-convert -q $< -o $@ --report $@.report.json --depfile $@.d

$(OUT)/cube-from-glb.obj: $(OUT)/cube.glb
	$(BIN)/meshtex-convert $< -o $@

-include $(wildcard $(OUT)/*.d)

clean:
	rm -rf $(OUT)

.PHONY: all clean
