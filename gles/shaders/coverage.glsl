// What the merge's alpha says of an eye pixel. Covered: merged from the hypotheses. Hidden: outside what the display
// shows (a visibility mask): black, neither filled nor weighing in the fill of others. A hole: no hypothesis
// covered it; the push-pull fills it.
const float kCovered = 1.0;
const float kHidden = 0.5;
const float kHole = 0.0;
bool isCovered(float a) { return a > 0.75; }
bool isHole(float a) { return a < 0.25; }
