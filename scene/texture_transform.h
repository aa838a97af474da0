#pragma once
// Moving appearance with the things that wear it. As in POV-Ray, a transformation written after a
// pigment, normal, texture or interior moves its patterns (every layer's) and its media's densities;
// ones written before do not. What a map holds moves with its owner when it is looked up.

#include "scene/interior.h"
#include "scene/material.h"
#include "scene/normal.h"
#include "scene/pigment.h"
#include "scene/texture.h"
#include "scene/transform.h"

namespace povtrace {

void transformPigment(Pigment& pigment, const Transform& step);
void transformNormal(Normal& normal, const Transform& step);
void transformTexture(Texture& texture, const Transform& step);  // every layer
void transformMedia(Media& media, const Transform& step);
void transformInterior(Interior& interior, const Transform& step);

}  // namespace povtrace
