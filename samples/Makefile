# The sample pipeline: runs every meshtex program on the embedded samples.
# make -C samples [BIN=../build/bin] [OUT=../build/samples]
BIN ?= ../build/bin
OUT ?= ../build/samples

MESHES := $(OUT)/cube.ply $(OUT)/cube.off $(OUT)/cube.stl $(OUT)/cube.om \
          $(OUT)/cube.drc $(OUT)/cube.glb $(OUT)/cube.gltf $(OUT)/cube-from-glb.obj

UV := $(OUT)/vase.obj $(OUT)/vase.info.txt $(OUT)/vase-cylinder.obj $(OUT)/cube-sphere.glb $(OUT)/cube-box.obj
SUBDIV := $(OUT)/cube-smooth.obj $(OUT)/cube-limit.glb $(OUT)/cube-bumpy.obj $(OUT)/cube-fine.obj \
          $(OUT)/cube-bumpy-fine.obj
MAPS := $(OUT)/bumps-normal.png
ATLAS := $(OUT)/cube-atlas.obj $(OUT)/cube-marble.png
RENDERS := $(OUT)/cube-render.png $(OUT)/cube-marble-render.png $(OUT)/cube-sheet.png
ASSET := $(OUT)/cube-atlas-normal.png $(OUT)/cube-asset.glb
DETAIL := $(OUT)/cube-detail-normal.png $(OUT)/cube-detail-ao.png $(OUT)/cube-detail-render.png
# The Khronos glTF-Validator, installed by scripts/install-deps (optional).
VALIDATOR ?= ../.oracle

all: $(OUT)/cube.info.txt $(OUT)/cube.info.json $(MESHES) $(UV) $(SUBDIV) $(MAPS) $(ATLAS) $(RENDERS) $(ASSET) $(DETAIL)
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

# The same, refined only where needed: the limit surface to 0.1 % of the
# diagonal, and the displaced surface to 0.002 units.
$(OUT)/cube-fine.obj: cube.obj | $(OUT)
	$(BIN)/meshtex-subdivide -q --tolerance 0.001 --tolerance-relative $< -o $@ --report $@.report.json --depfile $@.d

$(OUT)/cube-bumpy-fine.obj: cube.obj bumps.png | $(OUT)
	$(BIN)/meshtex-displace -q $< --height bumps.png --tolerance 0.002 --scale 0.05 --midlevel 0.5 -o $@ --report $@.report.json --depfile $@.d

# The height map as a tangent-space normal map: the texture spans one unit
# and its full range is 0.05 units high, as displaced above.
$(OUT)/bumps-normal.png: bumps.png | $(OUT)
	$(BIN)/meshtex-normalmap -q $< --height-range 0.05 --extent 1 -o $@ --report $@.report.json --depfile $@.d

# Solid texturing: the cube given a new atlas of its own (its UVs
# replaced), Perlin's marble baked into it with seam-exact gutters, and the
# result previewed.
$(OUT)/cube-atlas.obj: cube.obj | $(OUT)
	$(BIN)/meshtex-atlas -q --replace --resolution 256 $< -o $@ --report $@.report.json --depfile $@.d

$(OUT)/cube-marble.png: $(OUT)/cube-atlas.obj
	$(BIN)/meshtex-bake -q $< --texture marble --ramp marble --size 256 -o $@ --report $@.report.json --depfile $@.d

$(OUT)/cube-marble-render.png: $(OUT)/cube-atlas.obj $(OUT)/cube-marble.png
	$(BIN)/meshtex-render -q $< --albedo $(OUT)/cube-marble.png --size 256x256 --samples 2 -o $@ --report $@.report.json --depfile $@.d

# Four views with shadows and the UV seams drawn, on one sheet.
$(OUT)/cube-sheet.png: $(OUT)/cube-atlas.obj $(OUT)/cube-marble.png
	$(BIN)/meshtex-render -q $< --albedo $(OUT)/cube-marble.png --shadows --show-seams --views 4 --size 192x192 -o $@ --report $@.report.json --depfile $@.d

# The finished asset: the height map baked into a normal map over the
# atlas, and the marble and normal maps bound to the atlas mesh as one glTF
# PBR material (MikkTSpace tangents written with the normal map).
$(OUT)/cube-atlas-normal.png: bumps.png $(OUT)/cube-atlas.obj
	$(BIN)/meshtex-normalmap -q $< --mesh $(OUT)/cube-atlas.obj --height-range 0.05 -o $@ --report $@.report.json --depfile $@.d

$(OUT)/cube-asset.glb: $(OUT)/cube-atlas.obj $(OUT)/cube-marble.png $(OUT)/cube-atlas-normal.png
	$(BIN)/meshtex-pack -q $< --base-color $(OUT)/cube-marble.png --normal $(OUT)/cube-atlas-normal.png --roughness 0.5 -o $@ --report $@.report.json --depfile $@.d

# Baking from a detailed mesh: the atlas cube subdivided (flat, five
# levels) and displaced by the height map is the detailed mesh; its
# normals and ambient occlusion are baked back into the plain cube's atlas
# by ray casting, and the cube previewed with the baked normal map. The
# rays start on a cage, the cube pushed 0.1 out along its averaged normals
# (a constant height of 1, scaled): from the hard-edged cube's own face
# normals, rays at its edges would run along the detail instead of into it.
$(OUT)/cube-detail.obj: $(OUT)/cube-atlas.obj bumps.png
	$(BIN)/meshtex-displace -q $< --height bumps.png --levels 5 --scheme bilinear --scale 0.05 --midlevel 0.5 -o $@ --report $@.report.json --depfile $@.d

$(OUT)/one.png: | $(OUT)
	$(BIN)/meshtex-bake -q cube.obj --texture 1 --size 4 --padding 0 -o $@

$(OUT)/cube-cage.obj: $(OUT)/cube-atlas.obj $(OUT)/one.png
	$(BIN)/meshtex-displace -q $< --height $(OUT)/one.png --scale 0.1 -o $@

$(OUT)/cube-detail-normal.png $(OUT)/cube-detail-ao.png &: $(OUT)/cube-atlas.obj $(OUT)/cube-detail.obj $(OUT)/cube-cage.obj
	$(BIN)/meshtex-bake -q $< --from $(OUT)/cube-detail.obj --cage $(OUT)/cube-cage.obj --map normal,ao --size 256 --max-distance 0.1 -o '$(OUT)/cube-detail-{map}.png' --report $(OUT)/cube-detail.report.json --depfile $(OUT)/cube-detail-normal.png.d --depfile-target $(OUT)/cube-detail-normal.png

$(OUT)/cube-detail-render.png: $(OUT)/cube-atlas.obj $(OUT)/cube-detail-normal.png
	$(BIN)/meshtex-render -q $< --normal-map $(OUT)/cube-detail-normal.png --size 256x256 --samples 2 -o $@ --report $@.report.json --depfile $@.d

# A preview: the cube with the height map as its albedo, framed
# automatically, trilinear filtering, 2 x 2 supersampling.
$(OUT)/cube-render.png: cube.obj bumps.png | $(OUT)
	$(BIN)/meshtex-render -q $< --albedo bumps.png --size 256x256 --samples 2 -o $@ --report $@.report.json --depfile $@.d

# The CI recipe: the outputs validated by meshtex-check (closed meshes,
# unit normals, a normal map with no texel off unit length; a JUnit report
# for the CI system to show; exit 1 on errors), the finished asset also by
# the Khronos glTF-Validator where installed, then compared with references
# committed in golden/, with tolerances rather than bytes, so a change of the
# last bits passes and a real regression fails (meshtex-diff exits 1).
check: all
	$(BIN)/meshtex-check -q --closed --format junit -o $(OUT)/check.xml \
	  $(OUT)/cube-smooth.obj $(OUT)/cube-bumpy.obj $(OUT)/cube-fine.obj $(OUT)/cube-atlas.obj \
	  $(OUT)/bumps-normal.png $(OUT)/cube-asset.glb $(OUT)/cube-detail-normal.png
	@if command -v node >/dev/null && [ -f $(VALIDATOR)/node_modules/gltf-validator/package.json ]; then \
	  node ../scripts/gltf-validate.js $(VALIDATOR) --forbid UNUSED_OBJECT --forbid UNUSED_MESH_TANGENT \
	    $(OUT)/cube-asset.glb; \
	else echo "glTF-Validator not installed (scripts/install-deps): cube-asset.glb not validated"; fi
	$(BIN)/meshtex-diff -q golden/bumps-normal.png $(OUT)/bumps-normal.png --fail 0.004
	$(BIN)/meshtex-diff -q golden/cube-render.png $(OUT)/cube-render.png --fail 0.02 --fail-percent 0.5
	$(BIN)/meshtex-diff -q golden/cube-detail-normal.png $(OUT)/cube-detail-normal.png --fail 0.02 --fail-percent 0.5
	$(BIN)/meshtex-diff -q golden/cube-detail-ao.png $(OUT)/cube-detail-ao.png --fail 0.02 --fail-percent 0.5
	$(BIN)/meshtex-diff -q golden/cube-smooth.obj $(OUT)/cube-smooth.obj --max-distance 1e-9 --hausdorff-error 1e-10 --relative

-include $(wildcard $(OUT)/*.d)

clean:
	rm -rf $(OUT)

.PHONY: all check clean
