#pragma once
// The view a model file gets when it brings none (a glTF without camera or lights, an OBJ): one
// directional light from above and in front, and the camera framing the whole model from above
// and to the side, so that a box shows three of its faces.
#include "scene/scene.hpp"

namespace motorka::scenefile {

// A light from above, right and in front of the default view (white, 0.9; ambient 0.25).
Light defaultLight();

// The camera looks at the centre of the drawn geometry's world bounding box (over the animation
// that plays, skins posed) from the direction kDefaultViewDirection, as close as keeps the whole
// box in view at the camera's aspect ratio; Camera::setAspect frames it again for another.
void frameScene(Scene& scene);

}  // namespace motorka::scenefile
