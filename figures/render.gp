# Renders the plot commands in the string `plotting` to out.png and out.pdf.
set terminal pngcairo size 1000,700 font 'DejaVu Sans,13' enhanced
set output out.'.png'
eval plotting
set terminal pdfcairo size 6in,4.2in font 'DejaVu Sans,9' enhanced
set output out.'.pdf'
eval plotting
set output
