// The sizes of the markers drawn over the character (joints, pins, the selected joint's limit
// gizmo), in pixels: the renderer's overlay pass draws them, the posing session's mouse grabs
// them, and both read them here so that what can be grabbed is at least what is drawn.
#pragma once

namespace marionette::markers {

// A joint's ring: radius to the ring's middle, ring thickness, and the outline around it.
inline constexpr double kJointRadius = 3.5;
inline constexpr double kJointRing = 1.6;
inline constexpr double kSelectedJointGrowth = 2.0;  // a selected or hovered joint's ring grows
// A pin's body point (a disc) and its target (a ring).
inline constexpr double kPinPointRadius = 5.0;
inline constexpr double kTargetRadius = 7.5;
inline constexpr double kTargetRing = 2.4;
inline constexpr double kHotGrowth = 2.5;  // a hovered, dragged or selected pin's markers grow
inline constexpr double kOutline = 1.2;    // dark outline around every marker
// The selected joint's limit gizmo: arcs of this radius about the joint, and its needle's tip.
inline constexpr double kLimitArcRadius = 34.0;
inline constexpr double kLimitArcGrabHalfWidth = 6.0;  // the arc is grabbed this close to it

// Extra pixels beyond a drawn marker's outer edge within which a press still grabs it.
inline constexpr double kGrabSlack = 4.0;

// The outer edge of a drawn pin target ring, grown (hovered), plus its outline.
inline constexpr double kPinDrawnEdge = kTargetRadius + kHotGrowth + 0.5 * kTargetRing + kOutline;
// A press this close to a pin's marker centre grabs the pin: the drawn ring plus kGrabSlack.
inline constexpr double kPinGrabRadius = kPinDrawnEdge + kGrabSlack;
// A joint's ring is grabbed within its drawn edge plus a pixel: the rings sit on the body, where a
// press pins it, and the fingers' joints are a few times that apart on screen.
inline constexpr double kJointDrawnEdge = kJointRadius + 0.5 * kJointRing + kOutline;
inline constexpr double kJointGrabRadius = kJointDrawnEdge + 1.0;

}  // namespace marionette::markers
