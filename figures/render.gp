# Renders the plot commands in the string `plotting` to out.png and out.pdf
# (twice as wide when the script sets wide = 1, for two panels side by side)
wide = exists("wide") ? wide : 0
# (and `tall` times as high, for a column of panels)
tall = exists("tall") ? tall : 1
set terminal pngcairo size (wide ? 1600 : 1000),700 * tall font 'DejaVu Sans,13' enhanced
set output out.'.png'
eval plotting
set terminal pdfcairo size (wide ? 10 : 6)in,(4.2 * tall)in font 'DejaVu Sans,9' enhanced
set output out.'.pdf'
eval plotting
set output
# cairo writes the time of drawing as the PDF's /CreationDate, the one byte
# range in which two drawings of the same data differ: it becomes the epoch,
# the same length (the PDF's byte offsets stay right), so a redraw gives
# the same file.
system(sprintf("sed -i -E 's#/CreationDate \\(D:[0-9]{14}Z\\)#/CreationDate (D:19700101000000Z)#' '%s.pdf'", out))
