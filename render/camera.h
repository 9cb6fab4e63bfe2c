// A MuJoCo free camera and the pinhole projection MuJoCo uses to render it, so that callers and
// tests know where a world point will appear in a rendered image.
//
// Frames and conventions
//  - All positions are in the WORLD frame, metres; angles in degrees (as in mjvCamera).
//  - Camera frame, exactly as mjv_updateCamera builds it for mjCAMERA_FREE
//    (a = azimuth, e = elevation):
//        forward = ( cos e cos a,  cos e sin a,  sin e )
//        up      = (-sin e cos a, -sin e sin a,  cos e )
//        right   = forward x up
//        position = lookat - distance * forward
//    So azimuth 90 looks along +y (world +x appears to the right); negative elevation looks down.
//  - Projection: symmetric perspective frustum with vertical field of view fovy (MuJoCo uses
//    m->vis.global.fovy for the free camera) and horizontal extent set by the image aspect
//    width/height, as in mjr_render. For a point with camera coordinates
//    (x, y, z) = (d.right, d.up, d.forward), d = p - position:
//        x_px = width/2  * (1 + x / (z * aspect * tan(fovy/2)))
//        y_px = height/2 * (1 - y / (z * tan(fovy/2)))
//  - Pixel coordinates: x to the right from the left edge, y DOWN from the top edge (Image row 0
//    = top). Pixel (i, j) covers [i, i+1) x [j, j+1); its centre is (i + 0.5, j + 0.5).
#pragma once

namespace switchopt::render {

struct CameraPose {
  double lookat[3] = {0, 0, 0};  // world frame, m: point the camera looks at (image centre)
  double distance_m = 2.0;       // from the camera position to lookat
  double azimuth_deg = 90.0;     // rotation about world +z; 0 looks along +x, 90 along +y
  double elevation_deg = -20.0;  // above the horizontal; negative looks down
};

// The camera's pose in the world frame (unit vectors; position in m).
struct CameraFrame {
  double position[3];
  double forward[3];
  double up[3];
  double right[3];
};

CameraFrame FreeCameraFrame(const CameraPose& cam);

struct PixelCoord {
  double x_px = 0;       // continuous pixel coordinate, right from the left image edge
  double y_px = 0;       // continuous pixel coordinate, down from the top image edge
  double depth_m = 0;    // distance along the camera's forward axis (> 0: in front)
  bool in_front = false; // depth_m > 0; x_px / y_px are meaningless otherwise
  bool in_image = false; // in_front and 0 <= x_px < width and 0 <= y_px < height
};

// Projects world point p_world (m) into a width x height image of the free camera `cam` with
// vertical field of view fovy_deg (pass m->vis.global.fovy). Near/far clipping is not applied.
PixelCoord ProjectToPixel(const CameraPose& cam, double fovy_deg, int width, int height,
                          const double p_world[3]);

}  // namespace switchopt::render
