# Development check (not CI): MediaPipe Face Mesh (pip install mediapipe==0.10.14, which carries its models) on head renders.
# Usage: npx tsx scripts/shoot-head.ts "rest@front a1@front ... f@three-quarter" && python3 scripts/head-facemesh-check.py [--confidence 0.9] /tmp/head-*.png
# Prints whether a face is found (Face Mesh at the given min_detection_confidence, default 0.3), the short-range face
# detector's score (a margin: how sure MediaPipe is that this is a face), the inner-lip opening (landmarks 13-14) as a
# share of face height (10-152) and the mouth width (61-291).
import sys
import cv2
import mediapipe as mp

args = sys.argv[1:]
confidence = 0.3
if args[:1] == ["--confidence"]:
    confidence = float(args[1])
    args = args[2:]
mesh = mp.solutions.face_mesh.FaceMesh(static_image_mode=True, max_num_faces=1, refine_landmarks=False, min_detection_confidence=confidence)
detector = mp.solutions.face_detection.FaceDetection(model_selection=0, min_detection_confidence=0.01)
for path in args:
    img = cv2.imread(path)
    if img is None:
        print(f"{path}: cannot read (expected a PNG/JPEG render, e.g. from scripts/shoot-head.ts)")
        continue
    h, w = img.shape[:2]
    rgb = cv2.cvtColor(img, cv2.COLOR_BGR2RGB)
    det = detector.process(rgb).detections
    score = f"{det[0].score[0]:.2f}" if det else "none"
    found = mesh.process(rgb)
    if not found.multi_face_landmarks:
        print(f"{path}: NO FACE (detector score {score})")
        continue
    L = found.multi_face_landmarks[0].landmark
    face_h = abs(L[152].y - L[10].y) * h
    gap = (L[14].y - L[13].y) * h
    width = abs(L[291].x - L[61].x) * w
    print(f"{path}: face found (detector score {score}), mouth opening {gap:.1f}px ({gap / face_h:.3f} of face height), mouth width {width:.1f}px")
