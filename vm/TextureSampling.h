// Texture sampling, written once over a lane type as vm/LaneOps.h writes the
// ALU rows: the scalar reference runs TextureSampler<float>, each SIMD
// backend TextureSampler<its lanes>, whose texel reads are gathers. So every
// backend filters with the same operations in the same order, and gets the
// same bits. One call samples one texture (an instruction's slot) at one
// coordinate a lane; each lane picks its own level and cube face.
//
// RGBA8 textures keep their bytes (a word a texel, a quarter of the floats'
// memory and one gather a texel) and are filtered as 0 to 255, scaled by
// 1 / 255 once at the end.
//
// The rules are GL ES 2.0 3.7.7 and GL ES 3.0 3.8.10: magnify at lod <= 0
// (and NaN), otherwise minify, through the mip chain when the texture has
// one; nearest or linear within a level; wrap modes per axis; a cube map's
// face by the major axis, GL ES 2.0 table 3.21, clamped to its edges. A
// lane's level and texel are kept inside the texture whatever its
// coordinate, so that the inactive lanes of a batch, which sample too, never
// read outside it.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>

#include "vm/LaneOps.h"
#include "vm/TextureView.h"

namespace lanevm::vm::math {

// The scalar lane type's gather and lane mask (the SIMD lane headers have their own).
inline int32_t gatherWords(const uint32_t* base, int32_t offset) { return int32_t(base[offset]); }
inline uint32_t laneBits(int32_t mask) { return mask != 0; }
// Lane 0's word.
inline int32_t firstLane(int32_t v) { return v; }
template <class V> int32_t firstLane(const V& v) {
  alignas(64) int32_t words[sizeof(V) / 4];
  v.store(words);
  return words[0];
}

// Each lane's RGBA texel, its index in `texels` per lane: the scalar lane's
// four words. A SIMD interpreter gives its own, which reads each lane's four
// words at once and transposes them (what its vertex inputs do).
struct ScalarTexels {
  static void read(const uint32_t* texels, int32_t texel, float out[4]) {
    for (int c = 0; c < 4; ++c) out[c] = std::bit_cast<float>(texels[size_t(texel) * 4 + size_t(c)]);
  }
};

template <class F, class Texels = ScalarTexels> class TextureSampler {
  using I = typename LaneTraits<F>::I;
  using O = Ops<F>;

 public:
  struct Rgba {
    F c[4];
  };

  explicit TextureSampler(const TextureView* texture) : t_(texture) {}

  // Texel offsets (textureOffset and the other *Offset lookups, GL ES 3.0
  // 3.8.10): whole texels added to u and v in the texel space of each level
  // sampled, before wrapping. Zero for the lookups without one.
  struct Offset {
    I u, v;
  };
  static Offset noOffset() { return {I(0), I(0)}; }

  // texture2D, texture2DLod; lod: the level of detail, or 0 to magnify.
  Rgba sample2D(F s, F t, F lod, const Offset& offset = noOffset()) const {
    if (!usable(SamplerDim::Tex2D)) return incomplete();
    return finish(sampleLevels(I(0), s, t, lod, t_->wrapS, t_->wrapT, offset));
  }

  // textureGrad: the level of detail log2 of the larger scale factor (the
  // gradients' lengths in level 0's texels) plus the bias, through the VM's
  // own log2 so that it is the same bits on every CPU; a zero gradient
  // gives -infinity, which magnifies.
  Rgba sample2DGrad(F s, F t, F dsdx, F dtdx, F dsdy, F dtdy, F bias, const Offset& offset = noOffset()) const {
    if (!usable(SamplerDim::Tex2D)) return incomplete();
    return finish(sampleLevels(I(0), s, t, O::FADD(gradientLod(dsdx, dtdx, dsdy, dtdy), bias), t_->wrapS, t_->wrapT,
                               offset));
  }

  Rgba sampleCube(const F r[3], F lod) const {
    if (!usable(SamplerDim::Cube)) return incomplete();
    const CubeFace f = faceAt(r);
    return onFace(f, finish(sampleFace(f, lod)));
  }

  // textureGrad on a cube map: the level of detail from the face's gradients.
  Rgba sampleCubeGrad(const F r[3], const F drdx[3], const F drdy[3], F bias) const {
    if (!usable(SamplerDim::Cube)) return incomplete();
    const CubeFace f = faceAt(r);
    return onFace(f, finish(sampleFace(f, O::FADD(cubeGradientLod(f, drdx, drdy), bias))));
  }

  // A 3D texture's texel offsets, and a lookup at an explicit level of
  // detail (0 magnifies) or from gradients plus a bias, as for 2D: filtered
  // within a level over x, y and z (trilinear: eight texels), and between
  // levels as sampleLevels does.
  struct Offset3 {
    I u, v, w;
  };
  Rgba sample3D(F s, F t, F r, F lod, const Offset3& offset) const {
    if (!usable(SamplerDim::Tex3D)) return incomplete();
    return finish(sampleVolumeLevels(s, t, r, lod, offset));
  }
  Rgba sample3DGrad(F s, F t, F r, const F dx[3], const F dy[3], F bias, const Offset3& offset) const {
    if (!usable(SamplerDim::Tex3D)) return incomplete();
    return finish(sampleVolumeLevels(s, t, r, O::FADD(levelOfDetail(dx, dy, 3), bias), offset));
  }

  // A 2D array's layer, GL ES 3.0 3.8.10: floor(r + 0.5) clamped to the
  // layers; then the layer is sampled as a 2D texture (the level of detail
  // from s and t alone).
  Rgba sample2DArray(F s, F t, F layer, F lod, const Offset& offset) const {
    if (!usable(SamplerDim::Tex2DArray)) return incomplete();
    return finish(sampleLevels(layerBase(layer), s, t, lod, t_->wrapS, t_->wrapT, offset));
  }
  Rgba sample2DArrayGrad(F s, F t, F layer, F dsdx, F dtdx, F dsdy, F dtdy, F bias, const Offset& offset) const {
    if (!usable(SamplerDim::Tex2DArray)) return incomplete();
    return finish(sampleLevels(layerBase(layer), s, t, O::FADD(gradientLod(dsdx, dtdx, dsdy, dtdy), bias), t_->wrapS,
                               t_->wrapT, offset));
  }

  // Shadow lookups (GL ES 3.0 3.8.16): with the texture's comparison on,
  // each texel's depth (its red) is compared with the reference (clamped to
  // [0, 1] for a fixed-point depth format), 1 where the compare function
  // passes and 0 where it fails, and the compared results are filtered as
  // colours are (so LINEAR blends four); with it off, the depth itself. The
  // result is one float; an incomplete texture gives 0.
  F shadow2D(F s, F t, F ref, F lod, const Offset& offset) const {
    if (!usable(SamplerDim::Tex2D)) return F(0.0f);
    const TextureSampler c = comparing(ref);
    return c.shadowResult(c.sampleLevels(I(0), s, t, lod, t_->wrapS, t_->wrapT, offset));
  }
  F shadow2DGrad(F s, F t, F ref, F dsdx, F dtdx, F dsdy, F dtdy, F bias, const Offset& offset) const {
    if (!usable(SamplerDim::Tex2D)) return F(0.0f);
    const TextureSampler c = comparing(ref);
    return c.shadowResult(
        c.sampleLevels(I(0), s, t, O::FADD(gradientLod(dsdx, dtdx, dsdy, dtdy), bias), t_->wrapS, t_->wrapT, offset));
  }
  F shadowCube(const F r[3], F ref, F lod) const {
    if (!usable(SamplerDim::Cube)) return F(0.0f);
    const TextureSampler c = comparing(ref);
    const CubeFace f = faceAt(r);
    return onFace(f, {{c.shadowResult(c.sampleFace(f, lod)), F(0.0f), F(0.0f), F(0.0f)}}).c[0];
  }
  F shadowCubeGrad(const F r[3], F ref, const F drdx[3], const F drdy[3], F bias) const {
    if (!usable(SamplerDim::Cube)) return F(0.0f);
    const TextureSampler c = comparing(ref);
    const CubeFace f = faceAt(r);
    return onFace(f, {{c.shadowResult(c.sampleFace(f, O::FADD(cubeGradientLod(f, drdx, drdy), bias))), F(0.0f), F(0.0f),
                       F(0.0f)}}).c[0];
  }
  F shadow2DArray(F s, F t, F layer, F ref, F lod, const Offset& offset) const {
    if (!usable(SamplerDim::Tex2DArray)) return F(0.0f);
    const TextureSampler c = comparing(ref);
    return c.shadowResult(c.sampleLevels(layerBase(layer), s, t, lod, t_->wrapS, t_->wrapT, offset));
  }
  F shadow2DArrayGrad(F s, F t, F layer, F ref, F dsdx, F dtdx, F dsdy, F dtdy, F bias, const Offset& offset) const {
    if (!usable(SamplerDim::Tex2DArray)) return F(0.0f);
    const TextureSampler c = comparing(ref);
    return c.shadowResult(c.sampleLevels(layerBase(layer), s, t, O::FADD(gradientLod(dsdx, dtdx, dsdy, dtdy), bias),
                                         t_->wrapS, t_->wrapT, offset));
  }

  // texelFetch: one texel, unfiltered, of a 2D level (z 0), a 3D level (z a
  // slice) or a 2D array (z a layer); (0, 0, 0, 0) outside it, for a level
  // that is not there, or for a cube map.
  Rgba fetch(I x, I y, I z, I lod) const {
    const bool array = usable(SamplerDim::Tex2DArray);
    if (!array && !usable(SamplerDim::Tex3D) && !usable(SamplerDim::Tex2D)) return {{F(0.0f), F(0.0f), F(0.0f), F(0.0f)}};
    const I levelInFace = clampLevel(lod);
    const I depth = array ? I(int32_t(t_->layers)) : levelAt(levelInFace).depth;
    const I insideZ = O::AND(O::ILE(I(0), z), O::ILT(z, depth));
    const I safeZ = O::SELECT(insideZ, z, I(0));
    // A layer is a run of levelCount levels; a 3D slice is within its level.
    const I index = array ? O::IADD(O::IMUL(safeZ, I(int32_t(t_->levelCount))), levelInFace) : levelInFace;
    const Level level = levelAt(index);
    const I inside = O::AND(O::AND(O::IEQ(levelInFace, lod), insideZ),
                            O::AND(O::AND(O::ILE(I(0), x), O::ILT(x, level.width)),
                                   O::AND(O::ILE(I(0), y), O::ILT(y, level.height))));
    const Rgba texel = finish(read(level, O::SELECT(inside, x, I(0)), O::SELECT(inside, y, I(0)),
                                   array ? I(0) : O::SELECT(inside, safeZ, I(0))));
    Rgba out;
    for (int c = 0; c < 4; ++c) out.c[c] = floatOf(O::AND(inside, bitsOf(texel.c[c])));
    return out;
  }

 private:
  // GLES's (0, 0, 0, 1), in ints for an integer texture.
  Rgba incomplete() const {
    return {{F(0.0f), F(0.0f), F(0.0f), t_ && t_->integer ? floatOf(I(1)) : F(1.0f)}};
  }
  static F pick(I mask, F a, F b) { return floatOf(O::SELECT(mask, bitsOf(a), bitsOf(b))); }
  static Rgba pick(I mask, const Rgba& a, const Rgba& b) {
    Rgba out;
    for (int c = 0; c < 4; ++c) out.c[c] = pick(mask, a.c[c], b.c[c]);
    return out;
  }
  // Exact when x == y, so filtering a uniform area returns its texel unchanged.
  static F lerp(F x, F y, F t) { return O::FADD(x, O::FMUL(t, O::FSUB(y, x))); }
  static Rgba lerp(const Rgba& x, const Rgba& y, F t) {
    Rgba out;
    for (int c = 0; c < 4; ++c) out.c[c] = lerp(x.c[c], y.c[c], t);
    return out;
  }
  // std::min and std::max's rule: the first unless the second is smaller (larger).
  static F minOf(F a, F b) { return pick(O::FLT(b, a), b, a); }
  static F maxOf(F a, F b) { return pick(O::FLT(a, b), b, a); }

  bool usable(SamplerDim dim) const { return t_ && t_->dim == dim && t_->levelCount > 0 && t_->texels && t_->levels; }

  // A level's width (0), height (1), depth (2) or first texel (3); `level`
  // counts over every face or layer.
  I levelWord(I level, int field) const {
    return gatherWords(t_->levels, O::IADD(O::IMUL(level, I(int32_t(kLevelWords))), I(field)));
  }
  I clampLevel(I level) const { return O::IMIN(O::IMAX(level, I(0)), I(int32_t(t_->levelCount) - 1)); }

  // i mod n, floored, for n > 0: exact through float for |i| <= 2^20 and n
  // <= 2^16, whose quotient rounds to within half of 1/n of itself.
  static I floorMod(I i, I n) {
    const I q = O::F2I(O::FLOOR(O::FDIV(O::I2F(i), O::I2F(n))));
    return O::ISUB(i, O::IMUL(q, n));
  }
  // The same, by a mask where n is a power of two.
  I modulo(I i, I n) const { return t_->powerOfTwo ? O::AND(i, O::ISUB(n, I(1))) : floorMod(i, n); }
  I wrap(I i, I size, Wrap mode) const {
    switch (mode) {
      case Wrap::ClampToEdge: return O::IMIN(O::IMAX(i, I(0)), O::ISUB(size, I(1)));
      case Wrap::MirroredRepeat: {
        const I period = O::IADD(size, size), m = modulo(i, period);
        return O::SELECT(O::ILT(m, size), m, O::ISUB(O::ISUB(period, I(1)), m));
      }
      case Wrap::Repeat: break;
    }
    return modulo(i, size);
  }
  // Texel coordinates, kept finite and small (NaN as 0) so that the int
  // conversion is defined and the modulo exact.
  static F texelSpace(F coordinate, F size) {
    const F u = O::FMUL(coordinate, size);
    return O::FMIN(O::FMAX(pick(O::ISNAN(u), F(0.0f), u), F(-1.0e6f)), F(1.0e6f));
  }

  // A level's place: its first texel and size, for each lane.
  struct Level {
    I first, width, height, depth;
  };
  // Gathered a lane at a time, but read once when every lane is on the one
  // level (most batches: a quad's lanes share their level nearly always).
  Level levelAt(I level) const {
    const int32_t first = firstLane(level);
    if (laneBits(O::IEQ(level, I(first))) == laneBits(O::IEQ(I(0), I(0)))) {
      const uint32_t* words = t_->levels + size_t(first) * kLevelWords;
      return {I(int32_t(words[3])), I(int32_t(words[0])), I(int32_t(words[1])), I(int32_t(words[2]))};
    }
    return {levelWord(level, 3), levelWord(level, 0), levelWord(level, 1), levelWord(level, 2)};
  }
  // A texel in the storage's own units: floats as they are, bytes as 0 to 255.
  Rgba read(const Level& level, I x, I y, I z = I(0)) const {
    const I row = O::IADD(O::IMUL(z, level.height), y);
    const I texel = O::IADD(level.first, O::IADD(O::IMUL(row, level.width), x));
    Rgba out;
    if (t_->format == TexelFormat::Rgba8) {
      const I word = gatherWords(t_->texels, texel);
      for (int c = 0; c < 4; ++c) out.c[c] = O::I2F(O::AND(O::USHR(word, I(8 * c)), I(255)));
    } else {
      Texels::read(t_->texels, texel, out.c);
    }
    if (!comparing_) return out;
    // A shadow lookup's texel: its depth (red, in GL's units) compared.
    const F depth = t_->format == TexelFormat::Rgba8 ? O::FDIV(out.c[0], F(255.0f)) : out.c[0];
    const F passed = floatOf(O::AND(compared(depth), bitsOf(F(1.0f))));
    return {{passed, passed, passed, passed}};
  }
  I compared(F depth) const {
    switch (t_->compare) {
      case CompareFunc::Never: return I(0);
      case CompareFunc::Less: return O::FLT(ref_, depth);
      case CompareFunc::Equal: return O::FEQ(ref_, depth);
      case CompareFunc::LessEqual: return O::FLE(ref_, depth);
      case CompareFunc::Greater: return O::FLT(depth, ref_);
      case CompareFunc::NotEqual: return O::FNE(ref_, depth);
      case CompareFunc::GreaterEqual: return O::FLE(depth, ref_);
      case CompareFunc::Always: case CompareFunc::None: break;
    }
    return O::IEQ(I(0), I(0));
  }
  // This sampler, comparing with `ref` when the texture's comparison is on.
  TextureSampler comparing(F ref) const {
    TextureSampler c = *this;
    c.comparing_ = t_->compare != CompareFunc::None;
    c.ref_ = t_->clampReference ? O::FMIN(O::FMAX(ref, F(0.0f)), F(1.0f)) : ref;
    return c;
  }
  // The compared results as they are; with comparison off, the depth in GL's units.
  F shadowResult(const Rgba& filtered) const { return comparing_ ? filtered.c[0] : finish(filtered).c[0]; }
  // The filtered value in GL's units: RGBA8 texels were filtered as 0 to
  // 255 and are scaled once, here (NEAREST gives exactly c / 255).
  // Then the texture's swizzle.
  Rgba finish(Rgba rgba) const {
    if (t_->format == TexelFormat::Rgba8)
      for (int c = 0; c < 4; ++c) rgba.c[c] = O::FDIV(rgba.c[c], F(255.0f));
    const auto& sw = t_->swizzle;
    if (sw[0] == 0 && sw[1] == 1 && sw[2] == 2 && sw[3] == 3) return rgba;
    const F one = t_->integer ? floatOf(I(1)) : F(1.0f);
    Rgba out;
    for (int c = 0; c < 4; ++c) out.c[c] = sw[c] < 4 ? rgba.c[sw[c]] : sw[c] == 4 ? F(0.0f) : one;
    return out;
  }

  Rgba filterLevel(I index, F s, F t, Filter filter, Wrap ws, Wrap wt, const Offset& offset) const {
    const Level level = levelAt(index);
    const I w = level.width, h = level.height;
    const F u = O::FADD(texelSpace(s, O::I2F(w)), O::I2F(offset.u));
    const F v = O::FADD(texelSpace(t, O::I2F(h)), O::I2F(offset.v));
    if (filter == Filter::Nearest) return read(level, wrap(O::F2I(O::FLOOR(u)), w, ws), wrap(O::F2I(O::FLOOR(v)), h, wt));
    const F uf = O::FSUB(u, F(0.5f)), vf = O::FSUB(v, F(0.5f));
    const F i0f = O::FLOOR(uf), j0f = O::FLOOR(vf);
    const F a = O::FSUB(uf, i0f), b = O::FSUB(vf, j0f);
    const I i0 = O::F2I(i0f), j0 = O::F2I(j0f);
    const I x0 = wrap(i0, w, ws), x1 = wrap(O::IADD(i0, I(1)), w, ws);
    const I y0 = wrap(j0, h, wt), y1 = wrap(O::IADD(j0, I(1)), h, wt);
    return lerp(lerp(read(level, x0, y0), read(level, x1, y0), a), lerp(read(level, x0, y1), read(level, x1, y1), a), b);
  }

  // The levels of a face: magnified from level 0, minified from level 0 or
  // through the chain, each lane by its own lod. at(level, filter) filters
  // one level of the face (a level within it, for each lane).
  template <class FilterAt> Rgba chooseLevels(F unclamped, FilterAt at) const {
    const F lod = maxOf(minOf(unclamped, F(t_->maxLod)), F(t_->minLod));  // NaN stays NaN, and magnifies
    const I magnify = O::NOT(O::FLT(F(0.0f), lod));
    const uint32_t magnified = laneBits(magnify), all = laneBits(O::IEQ(I(0), I(0)));
    Rgba mag{}, min{};
    if (magnified) mag = at(I(0), t_->magFilter);
    if (magnified == all) return mag;
    if (!t_->mipmapped) {
      min = at(I(0), t_->minFilter);
    } else {
      const F maxLevel(float(t_->levelCount - 1));
      const F d = minOf(lod, maxLevel);
      if (t_->mipFilter == Filter::Nearest) {
        const F above = minOf(O::FSUB(O::CEIL(O::FADD(d, F(0.5f))), F(1.0f)), maxLevel);
        const I level = O::SELECT(O::FLE(d, F(0.5f)), I(0), O::F2I(above));
        min = at(clampLevel(level), t_->minFilter);
      } else {
        const F floorD = O::FLOOR(d);
        const I l0 = clampLevel(O::F2I(floorD)), l1 = O::IMIN(O::IADD(l0, I(1)), I(int32_t(t_->levelCount) - 1));
        min = lerp(at(l0, t_->minFilter), at(l1, t_->minFilter), O::FSUB(d, floorD));
      }
    }
    return magnified ? pick(magnify, mag, min) : min;
  }

  // A 2D face or layer's levels, from `base`.
  Rgba sampleLevels(I base, F s, F t, F lod, Wrap ws, Wrap wt, const Offset& offset) const {
    return chooseLevels(lod, [&](I level, Filter filter) {
      return filterLevel(O::IADD(base, level), s, t, filter, ws, wt, offset);
    });
  }

  I layerBase(F layer) const {
    const F nearest = O::FLOOR(O::FADD(layer, F(0.5f)));
    // Kept finite and small (NaN as layer 0) before the conversion.
    const F bounded = O::FMIN(O::FMAX(pick(O::ISNAN(nearest), F(0.0f), nearest), F(0.0f)), F(float(t_->layers - 1)));
    return O::IMUL(O::F2I(bounded), I(int32_t(t_->levelCount)));
  }

  // One level of a 3D texture, nearest or trilinear.
  Rgba filterVolume(I index, F s, F t, F r, Filter filter, const Offset3& offset) const {
    const Level level = levelAt(index);
    const I w = level.width, h = level.height, d = level.depth;
    const F u = O::FADD(texelSpace(s, O::I2F(w)), O::I2F(offset.u));
    const F v = O::FADD(texelSpace(t, O::I2F(h)), O::I2F(offset.v));
    const F q = O::FADD(texelSpace(r, O::I2F(d)), O::I2F(offset.w));
    if (filter == Filter::Nearest)
      return read(level, wrap(O::F2I(O::FLOOR(u)), w, t_->wrapS), wrap(O::F2I(O::FLOOR(v)), h, t_->wrapT),
                  wrap(O::F2I(O::FLOOR(q)), d, t_->wrapR));
    const F uf = O::FSUB(u, F(0.5f)), vf = O::FSUB(v, F(0.5f)), qf = O::FSUB(q, F(0.5f));
    const F i0f = O::FLOOR(uf), j0f = O::FLOOR(vf), k0f = O::FLOOR(qf);
    const F a = O::FSUB(uf, i0f), b = O::FSUB(vf, j0f), c = O::FSUB(qf, k0f);
    const I i0 = O::F2I(i0f), j0 = O::F2I(j0f), k0 = O::F2I(k0f);
    const I x0 = wrap(i0, w, t_->wrapS), x1 = wrap(O::IADD(i0, I(1)), w, t_->wrapS);
    const I y0 = wrap(j0, h, t_->wrapT), y1 = wrap(O::IADD(j0, I(1)), h, t_->wrapT);
    const I z0 = wrap(k0, d, t_->wrapR), z1 = wrap(O::IADD(k0, I(1)), d, t_->wrapR);
    auto slice = [&](I z) {
      return lerp(lerp(read(level, x0, y0, z), read(level, x1, y0, z), a),
                  lerp(read(level, x0, y1, z), read(level, x1, y1, z), a), b);
    };
    return lerp(slice(z0), slice(z1), c);
  }

  Rgba sampleVolumeLevels(F s, F t, F r, F lod, const Offset3& offset) const {
    return chooseLevels(lod, [&](I level, Filter filter) { return filterVolume(level, s, t, r, filter, offset); });
  }

  F gradientLod(F dsdx, F dtdx, F dsdy, F dtdy) const {
    const F dx[2] = {dsdx, dtdx}, dy[2] = {dsdy, dtdy};
    return levelOfDetail(dx, dy, 2);
  }
  // log2 of the larger of the gradients' lengths in level 0's texels (over
  // s and t, and r for a 3D texture).
  F levelOfDetail(const F* dx, const F* dy, int axes) const {
    const F size[3] = {O::I2F(levelWord(I(0), 0)), O::I2F(levelWord(I(0), 1)), O::I2F(levelWord(I(0), 2))};
    auto length = [&](const F* d) {
      F sum = O::FMUL(O::FMUL(d[0], size[0]), O::FMUL(d[0], size[0]));
      for (int a = 1; a < axes; ++a) sum = O::FADD(sum, O::FMUL(O::FMUL(d[a], size[a]), O::FMUL(d[a], size[a])));
      return O::SQRT(sum);
    };
    return O::LOG2(maxOf(length(dx), length(dy)));
  }

  // GL ES 2.0 table 3.21, lane by lane: the major axis picks the face (x
  // first, then y, on ties), and the other two, with the face's signs, give
  // sc and tc. A vector's (sc, tc, ma) by the same face rule: the signs of
  // its own major component are taken from r's.
  struct Axes {
    F sc, tc, ma;
  };
  struct CubeFace {
    I xMajor, yMajor, positive;  // masks; z major where neither
    I face;
    F sc, tc, ma;
    Axes axes(const F d[3]) const {
      const F pz = pick(positive, O::FNEG(d[2]), d[2]), nx = pick(positive, d[0], O::FNEG(d[0]));
      const F ty = pick(positive, d[2], O::FNEG(d[2]));
      const F sc = pick(xMajor, pz, pick(yMajor, d[0], nx));
      const F tc = pick(yMajor, ty, O::FNEG(d[1]));
      const F ma = pick(xMajor, pick(positive, d[0], O::FNEG(d[0])),
                        pick(yMajor, pick(positive, d[1], O::FNEG(d[1])), pick(positive, d[2], O::FNEG(d[2]))));
      return {sc, tc, ma};
    }
  };
  CubeFace faceAt(const F r[3]) const {
    const F ax = O::FABS(r[0]), ay = O::FABS(r[1]), az = O::FABS(r[2]);
    CubeFace f;
    f.xMajor = O::AND(O::FLE(ay, ax), O::FLE(az, ax));
    f.yMajor = O::AND(O::NOT(f.xMajor), O::FLE(az, ay));
    const F major = pick(f.xMajor, r[0], pick(f.yMajor, r[1], r[2]));
    f.positive = O::FLE(F(0.0f), major);
    const I axis = O::SELECT(f.xMajor, I(0), O::SELECT(f.yMajor, I(2), I(4)));
    f.face = O::IADD(axis, O::SELECT(f.positive, I(0), I(1)));
    const Axes a = f.axes(r);
    f.sc = a.sc;
    f.tc = a.tc;
    f.ma = pick(f.xMajor, ax, pick(f.yMajor, ay, az));
    return f;
  }
  Rgba sampleFace(const CubeFace& f, F lod) const {
    const F s = O::FMUL(F(0.5f), O::FADD(O::FDIV(f.sc, f.ma), F(1.0f)));
    const F t = O::FMUL(F(0.5f), O::FADD(O::FDIV(f.tc, f.ma), F(1.0f)));
    const I base = O::IMUL(f.face, I(int32_t(t_->levelCount)));
    if (!t_->seamless) return sampleLevels(base, s, t, lod, Wrap::ClampToEdge, Wrap::ClampToEdge, noOffset());
    return chooseLevels(lod, [&](I level, Filter filter) { return filterSeamless(f.face, level, s, t, filter); });
  }

  // One level of a cube face, its LINEAR taps past an edge read from the
  // face beside it: the tap's texel centre as a direction (GL ES 2.0 table
  // 3.21 backwards), then that direction's face and texel, clamped to it. A
  // tap past two edges at once (a corner) takes the texel its direction
  // falls in. NEAREST never leaves the face.
  Rgba filterSeamless(I face, I levelInFace, F s, F t, Filter filter) const {
    const I count(int32_t(t_->levelCount));
    const Level level = levelAt(O::IADD(O::IMUL(face, count), levelInFace));
    const I n = level.width;  // faces are square
    const F size = O::I2F(n), u = texelSpace(s, size), v = texelSpace(t, size);
    if (filter == Filter::Nearest)
      return read(level, wrap(O::F2I(O::FLOOR(u)), n, Wrap::ClampToEdge), wrap(O::F2I(O::FLOOR(v)), n, Wrap::ClampToEdge));
    const F uf = O::FSUB(u, F(0.5f)), vf = O::FSUB(v, F(0.5f));
    const F i0f = O::FLOOR(uf), j0f = O::FLOOR(vf);
    const F a = O::FSUB(uf, i0f), b = O::FSUB(vf, j0f);
    const I i0 = O::F2I(i0f), j0 = O::F2I(j0f);
    auto tap = [&](I i, I j) {
      const I inside = O::AND(O::AND(O::ILE(I(0), i), O::ILT(i, n)), O::AND(O::ILE(I(0), j), O::ILT(j, n)));
      const Rgba own = read(level, wrap(i, n, Wrap::ClampToEdge), wrap(j, n, Wrap::ClampToEdge));
      if (laneBits(inside) == laneBits(O::IEQ(I(0), I(0)))) return own;
      // The texel centre on the face's plane, sc and tc in [-1, 1] inside it.
      const F sc = O::FSUB(O::FDIV(O::FMUL(F(2.0f), O::FADD(O::I2F(i), F(0.5f))), size), F(1.0f));
      const F tc = O::FSUB(O::FDIV(O::FMUL(F(2.0f), O::FADD(O::I2F(j), F(0.5f))), size), F(1.0f));
      F r[3];
      faceDirection(face, sc, tc, r);
      const CubeFace other = faceAt(r);
      const F s2 = O::FMUL(F(0.5f), O::FADD(O::FDIV(other.sc, other.ma), F(1.0f)));
      const F t2 = O::FMUL(F(0.5f), O::FADD(O::FDIV(other.tc, other.ma), F(1.0f)));
      const Level there = levelAt(O::IADD(O::IMUL(other.face, count), levelInFace));
      const Rgba across = read(there, wrap(O::F2I(O::FLOOR(texelSpace(s2, size))), n, Wrap::ClampToEdge),
                               wrap(O::F2I(O::FLOOR(texelSpace(t2, size))), n, Wrap::ClampToEdge));
      return pick(inside, own, across);
    };
    const I i1 = O::IADD(i0, I(1)), j1 = O::IADD(j0, I(1));
    return lerp(lerp(tap(i0, j0), tap(i1, j0), a), lerp(tap(i0, j1), tap(i1, j1), a), b);
  }
  // The direction of the point (sc, tc) of a face: table 3.21 backwards
  // (+X: sc = -rz, tc = -ry; -X: sc = rz, tc = -ry; +Y: sc = rx, tc = rz;
  // -Y: sc = rx, tc = -rz; +Z: sc = rx, tc = -ry; -Z: sc = -rx, tc = -ry).
  static void faceDirection(I face, F sc, F tc, F r[3]) {
    const F one(1.0f), minusOne(-1.0f), nsc = O::FNEG(sc), ntc = O::FNEG(tc);
    const F x[6] = {one, minusOne, sc, sc, sc, nsc};
    const F y[6] = {ntc, ntc, one, minusOne, ntc, ntc};
    const F z[6] = {nsc, sc, tc, ntc, one, minusOne};
    r[0] = x[5];
    r[1] = y[5];
    r[2] = z[5];
    for (int k = 4; k >= 0; --k) {
      const I is = O::IEQ(face, I(k));
      r[0] = pick(is, x[k], r[0]);
      r[1] = pick(is, y[k], r[1]);
      r[2] = pick(is, z[k], r[2]);
    }
  }
  // r = 0 (no major axis) samples as incomplete.
  Rgba onFace(const CubeFace& f, const Rgba& texel) const { return pick(O::FLT(F(0.0f), f.ma), texel, incomplete()); }

  // The gradients of the face's (s, t), from the major axis at r:
  // d(sc / ma) = (dsc * ma - sc * dma) / ma^2, halved for [0, 1].
  F cubeGradientLod(const CubeFace& f, const F drdx[3], const F drdy[3]) const {
    const F ma2 = O::FMUL(f.ma, f.ma);
    auto faceGradient = [&](const F d[3], F& ds, F& dt) {
      const Axes a = f.axes(d);
      ds = O::FDIV(O::FMUL(F(0.5f), O::FSUB(O::FMUL(a.sc, f.ma), O::FMUL(f.sc, a.ma))), ma2);
      dt = O::FDIV(O::FMUL(F(0.5f), O::FSUB(O::FMUL(a.tc, f.ma), O::FMUL(f.tc, a.ma))), ma2);
    };
    F dsdx, dtdx, dsdy, dtdy;
    faceGradient(drdx, dsdx, dtdx);
    faceGradient(drdy, dsdy, dtdy);
    return gradientLod(dsdx, dtdx, dsdy, dtdy);
  }

  const TextureView* t_;
  bool comparing_ = false;  // a shadow lookup with the texture's comparison on
  F ref_{0.0f};
};

}  // namespace lanevm::vm::math
