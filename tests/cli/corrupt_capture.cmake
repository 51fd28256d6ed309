# cmake -DSOURCE=capture -DTARGET=copy -DIMAGE=images/aXX_bXX_gXX_dXX.png -P corrupt_capture.cmake
# Copies a capture set and replaces one image with bytes that are not an image.
file(REMOVE_RECURSE ${TARGET})
file(COPY ${SOURCE}/ DESTINATION ${TARGET})
file(WRITE ${TARGET}/${IMAGE} "this is not a PNG file")
