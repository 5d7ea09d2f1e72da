# The sample pipeline: runs every meshtex program on the embedded samples.
# make -C samples [BIN=../build/bin] [OUT=../build/samples]
BIN ?= ../build/bin
OUT ?= ../build/samples

MESHES := $(OUT)/cube.ply $(OUT)/cube.off $(OUT)/cube.stl $(OUT)/cube.om \
          $(OUT)/cube.drc $(OUT)/cube.glb $(OUT)/cube.gltf $(OUT)/cube-from-glb.obj

UV := $(OUT)/vase.obj $(OUT)/vase.info.txt $(OUT)/vase-cylinder.obj $(OUT)/cube-sphere.glb $(OUT)/cube-box.obj
SUBDIV := $(OUT)/cube-smooth.obj $(OUT)/cube-limit.glb $(OUT)/cube-bumpy.obj

all: $(OUT)/cube.info.txt $(OUT)/cube.info.json $(MESHES) $(UV) $(SUBDIV)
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

# UV assignment: a vase revolved from its profile to within 1e-3 of the
# smooth curve's surface, then re-mapped by projection; the cube re-mapped.
$(OUT)/vase.obj: vase.profile | $(OUT)
	$(BIN)/meshtex-revolve -q $< --smooth catmull-rom --tolerance 1e-3 -o $@ --report $@.report.json --depfile $@.d

$(OUT)/vase.info.txt: $(OUT)/vase.obj
	$(BIN)/meshtex-info $< > $@

$(OUT)/vase-cylinder.obj: $(OUT)/vase.obj
	$(BIN)/meshtex-uv -q --map cylinder --replace $< -o $@ --report $@.report.json --depfile $@.d

$(OUT)/cube-sphere.glb: cube.obj | $(OUT)
	$(BIN)/meshtex-uv -q --map sphere --replace $< -o $@ --report $@.report.json --depfile $@.d

$(OUT)/cube-box.obj: cube.obj | $(OUT)
	$(BIN)/meshtex-uv -q --map box --replace $< -o $@ --report $@.report.json --depfile $@.d

# Subdivision: two Catmull-Clark levels keeping the UV seams and the sample's
# semi-sharp crease ring, and one level pushed onto the limit surface.
$(OUT)/cube-smooth.obj: cube.obj | $(OUT)
	$(BIN)/meshtex-subdivide -q --levels 2 $< -o $@ --report $@.report.json --depfile $@.d

$(OUT)/cube-limit.glb: cube.obj | $(OUT)
	$(BIN)/meshtex-subdivide -q --levels 1 --limit --limit-normals $< -o $@ --report $@.report.json --depfile $@.d

# Displacement: the cube subdivided three levels and displaced by a 16-bit
# height map around its midlevel, welded across the UV seams.
$(OUT)/cube-bumpy.obj: cube.obj bumps.png | $(OUT)
	$(BIN)/meshtex-displace -q $< --height bumps.png --levels 3 --scale 0.05 --midlevel 0.5 -o $@ --report $@.report.json --depfile $@.d

-include $(wildcard $(OUT)/*.d)

clean:
	rm -rf $(OUT)

.PHONY: all clean
