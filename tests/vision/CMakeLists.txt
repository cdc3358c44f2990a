# The tests write and read image and video files directly (the product goes through
# playmaker/vision/media.h).
playmaker_test(vision LIBS playmaker_vision playmaker_sim_vision opencv_imgcodecs opencv_videoio)
